#!/bin/bash
# Runs freerun case files one after the other (OMP_NUM_THREADS=1, nice, /usr/bin/time -v),
# each from its own folder; the log (with peak memory) goes beside the run's output.
# Usage: bash results/run_cases.sh build/freerun CASE.json...
set -u
FR=$(realpath "$1"); shift
for c in "$@"; do
  dir=$(dirname "$c"); base=$(basename "$c" .json)
  mkdir -p "$dir/../runs/$base"
  (cd "$dir" && OMP_NUM_THREADS=1 nice -n 10 /usr/bin/time -v "$FR" cfd run "$base.json" > "../runs/$base/log.txt" 2>&1)
  echo "$c exit $? $(grep -v '^\s' "$dir/../runs/$base/log.txt" | grep -v 'Command exited' | tail -1)"
done
