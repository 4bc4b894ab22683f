#!/usr/bin/env bash
# Regenerates results/remus100/: REMUS 100 (Prestero 2001) turns and zig-zags with the
# fast model. Keeps the metrics, the sidecars and a coarse (0.5 s) copy of each history.
set -euo pipefail
cd "$(dirname "$0")/../.."
out=results/remus100
for m in turn-starboard-15 turn-port-15 zigzag-10-10 zigzag-20-20 straight; do
  build/freerun simulate cases/remus100/vehicle.json cases/remus100/manoeuvres/$m.json -o /tmp/freerun-remus/$m > /dev/null
  mkdir -p $out/$m
  cp /tmp/freerun-remus/$m/metrics.json /tmp/freerun-remus/$m/trajectory.json $out/$m/
  awk -F, 'NR == 1 || (NR - 2) % 10 == 0' /tmp/freerun-remus/$m/trajectory.csv > $out/$m/trajectory-coarse.csv
done
build/freerun simulate cases/remus100/vehicle.json cases/remus100/manoeuvres/{turn-starboard-15,turn-port-15,zigzag-10-10,zigzag-20-20,straight}.json > $out/metrics-table.txt
cat $out/metrics-table.txt
