#!/usr/bin/env bash
# Regenerates results/bb2-rom/: BB2 (provisional coefficients) turns, zig-zags and straight runs with the
# fast model. Keeps the metrics, the sidecars and a coarse (0.5 s) copy of each history.
set -euo pipefail
cd "$(dirname "$0")/../.."
out=results/bb2-rom
for m in turn-port-20 turn-port-30 turn-starboard-20 zigzag-20-20 zigzag-10-10 vertical-zigzag-10-5 straight-0_73 straight-0_97 straight-1_19; do
  build/freerun simulate cases/bb2/vehicle.json cases/bb2/manoeuvres/$m.json --coefficients cases/bb2/coefficients-provisional.json -o /tmp/freerun-bb2/$m > /dev/null
  mkdir -p $out/$m
  cp /tmp/freerun-bb2/$m/metrics.json /tmp/freerun-bb2/$m/trajectory.json $out/$m/
  awk -F, 'NR == 1 || (NR - 2) % 10 == 0' /tmp/freerun-bb2/$m/trajectory.csv > $out/$m/trajectory-coarse.csv
done
build/freerun simulate cases/bb2/vehicle.json cases/bb2/manoeuvres/{turn-port-20,turn-port-30,zigzag-20-20,zigzag-10-10,straight-0_73,straight-0_97,straight-1_19}.json --coefficients cases/bb2/coefficients-provisional.json > $out/metrics-table.txt
cat $out/metrics-table.txt
