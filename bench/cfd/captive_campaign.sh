#!/bin/bash
# Wall time of a native captive CFD campaign (issue 5 benchmark): runs
#   freerun cfd captive PROGRAMME --engine native --level LEVEL --parallel-runs P
# into a fresh directory, then summarises the wall time of the whole campaign and per
# run, by test, with captive_campaign_timing.py. Never part of the CI test step.
#
# Usage (from the repository root):
#   bash bench/cfd/captive_campaign.sh FREERUN PROGRAMME VEHICLE SETTINGS LEVEL OUTDIR [PARALLEL] [RUNS]
#   bash bench/cfd/captive_campaign.sh build/freerun cases/bb2/programme-standard.json \
#        cases/bb2/vehicle.json cases/bb2/cfd-captive-sailplanes.json coarse /tmp/bb2-std-coarse 2
# RUNS (optional): a comma-separated list of test names of the programme to keep (a subset
# for a per-test estimate at a finer level), e.g. "drift,sway".
# MESH (environment, optional): the mesh spec (--mesh; default the runner's, cfd-mesh.json
# beside the vehicle), e.g. MESH=cases/bb2/cfd-mesh-casing.json for cfd-captive-casing.json.
# Writes OUTDIR/campaign.log and OUTDIR/timing.json.
set -euo pipefail
FR=$(realpath "$1"); PROG=$(realpath "$2"); VEH=$(realpath "$3"); SET=$(realpath "$4")
LEVEL=$5; OUT=$6; PAR=${7:-2}; RUNS=${8:-}
HERE=$(cd "$(dirname "$0")" && pwd)
mkdir -p "$OUT"
if [ -n "$RUNS" ]; then
  python3 - "$PROG" "$OUT/programme.json" "$RUNS" <<'EOF'
import json, sys
p = json.load(open(sys.argv[1]))
keep = sys.argv[3].split(",")
p["tests"] = [t for t in p["tests"] if t["name"] in keep]
missing = set(keep) - {t["name"] for t in p["tests"]}
if missing:
    sys.exit(f"{sys.argv[1]}: no test named {sorted(missing)} in 'tests'")
json.dump(p, open(sys.argv[2], "w"), indent=1)
EOF
  PROG=$OUT/programme.json
fi
start=$(date +%s.%N)
mesh_arg=()
if [ -n "${MESH:-}" ]; then mesh_arg=(--mesh "$(realpath "$MESH")"); fi
OMP_NUM_THREADS=1 "$FR" cfd captive "$PROG" --engine native --vehicle "$VEH" --settings "$SET" "${mesh_arg[@]}" \
  --level "$LEVEL" --np 1 --parallel-runs "$PAR" -o "$OUT/campaign" 2>&1 | tee "$OUT/campaign.log" | grep '^\['
end=$(date +%s.%N)
python3 "$HERE/captive_campaign_timing.py" "$OUT/campaign.log" --programme "$PROG" \
  --wall-s "$(echo "$end - $start" | bc)" --level "$LEVEL" --parallel-runs "$PAR" \
  --version "$("$FR" --version)" -o "$OUT/timing.json"
