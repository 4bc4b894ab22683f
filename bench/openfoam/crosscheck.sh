#!/usr/bin/env bash
# Issue 8 item 3: the same captive tests on the same polyMesh with both engines, into
# results/openfoam-crosscheck/ (records, comparison tables, logs with wall times).
#
#   bash bench/openfoam/crosscheck.sh [laminar|suboff|all] [SCRATCH]
#
# laminar  6:1 spheroid, Re_L = 300, the 1,792-cell full mesh of the native captive tests
#          and its next finer level: tow, 6 deg drift, PMM pure yaw, and rotating arm
#          (r' = +-0.3, and 0.3 with 6 deg drift); OpenFOAM (freerun cfd captive --engine
#          openfoam) and the native engine (build/bench/native_captive,
#          cfd/captive_runner); two minutes.
# suboff   bare SUBOFF, k-omega SST at 3.046 m/s: straight tow with both engines on the same
#          wedge polyMesh at coarse and medium (bench/openfoam/simplefoam_vs_freerun.sh);
#          6 deg drift and PMM pure yaw with OpenFOAM on the full revolution (the native
#          solver diverges on the full-revolution SUBOFF meshes); an hour on one core.
# Needs build/freerun, build/bench/native_captive, build/bench/compare_records, OpenFOAM.
set -u
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
root="$(cd "$here/../.." && pwd)"
what="${1:-all}"
tmp="${2:-/tmp/freerun-crosscheck}"
res="$root/results/openfoam-crosscheck"
fr="$root/build/freerun"
export OMP_NUM_THREADS=1
mkdir -p "$tmp" "$res/records"

if [[ "$what" == laminar || "$what" == all ]]; then
  L="$res/laminar"
  # two levels of the same mesh spec (ratio sqrt 2 in each direction): 1,792 and 5,184 cells
  for level in medium fine; do
    sfx=$([ $level = medium ] && echo "" || echo "-$level")
    # programme.json: tow, drift, PMM yaw; programme-arm.json: rotating arm (SRFSimpleFoam)
    for prog in "" -arm; do
      t="$tmp/laminar$prog$sfx"
      rm -rf "$t"; mkdir -p "$t"
      "$fr" cfd captive "$L/programme$prog.json" --engine openfoam --vehicle "$root/tests/openfoam/data/spheroid-vehicle.json" \
        --mesh "$L/mesh.json" --level $level --settings "$L/openfoam-settings.json" -o "$t/openfoam" \
        | tee "$L/openfoam$prog$sfx.log"
      "$root/build/bench/native_captive" "$L/programme$prog.json" "$L/native-settings$sfx.json" "$t/native" \
        | tee "$L/native$prog$sfx.log"
      r="$res/records/laminar$prog$sfx"
      rm -rf "$r"; mkdir -p "$r/openfoam" "$r/native"
      cp "$t"/openfoam/*.{csv,json} "$r/openfoam/"; rm -f "$r/openfoam/campaign.json"
      cp "$t"/native/*.{csv,json} "$r/native/"; rm -f "$r/native/campaign.json"
      "$root/build/bench/compare_records" "$t/openfoam" "$t/native" OpenFOAM freerun > "$L/comparison$prog$sfx.md"
      cat "$L/comparison$prog$sfx.md"
    done
  done
fi

if [[ "$what" == suboff || "$what" == all ]]; then
  # straight tow, both engines, same wedge polyMesh (O-grid mesher): the issue-4 benchmark
  # script at the coarse and medium levels
  bash "$here/simplefoam_vs_freerun.sh" coarse "$tmp/suboff-tow-coarse" "$res/suboff-tow-coarse.md"
  bash "$here/simplefoam_vs_freerun.sh" medium "$tmp/suboff-tow-medium" "$res/benchmark-simplefoam.md"
  # drift and PMM yaw with OpenFOAM on the full revolution (66,330 cells at coarse with the
  # C-topology mesher of December 2026; the native solver diverged on these meshes)
  rm -rf "$tmp/suboff"; mkdir -p "$tmp/suboff"
  "$fr" cfd captive "$res/programme.json" --engine openfoam --vehicle "$root/cases/suboff/vehicle.json" \
    --level coarse --cells-theta 16 --settings "$res/openfoam-settings.json" -o "$tmp/suboff/openfoam" \
    | tee "$res/suboff-openfoam.log"
fi
