#!/bin/bash
# The TMR flat plate with freerun's SST: the resource's nested grid family and its y+ study,
# each wall treatment (cfd/models/sst_model.hpp). Runs go to RUN_DIR (outside the tree, large);
# summarise.py writes summary.json here from them. One thread per run, two runs at a time.
# Usage: bash results/tmr-flatplate/run.sh build/freerun [RUN_DIR] [--dx DX] [family|yplus|wallfn...]
set -u
FR=$(realpath "$1"); shift
RUN=${1:-/tmp/freerun-tmr-flatplate}; shift || true
HERE=$(cd "$(dirname "$0")" && pwd)
python3 "$HERE/make_cases.py" "$RUN" "$@" > "$RUN.cases"
xargs -P 2 -I{} sh -c 'c={}; OMP_NUM_THREADS=1 nice -n 10 "$0" cfd run "$c" > "${c%.json}.log" 2>&1; echo "$c exit $?"' "$FR" < "$RUN.cases"
python3 "$HERE/summarise.py" "$RUN"
