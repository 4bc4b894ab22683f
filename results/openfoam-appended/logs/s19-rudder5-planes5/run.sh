#!/usr/bin/env bash
# Captive run 'rudder_dr5' (plane_sweep) as an OpenFOAM v1912 case, written by freerun 0.1.0+29ae73d7f79b.
# Run with: bash run.sh (from anywhere). Cleans the outputs of an earlier run first.
# Batch systems: MPIRUN may name the launcher (default mpirun).
set -u
cd "$(dirname "${BASH_SOURCE[0]}")"
export WM_PROJECT_DIR="${WM_PROJECT_DIR:-/usr/share/openfoam}"
if [ "$(id -u)" = 0 ]; then export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1; fi
case_id=4d593b244989c8e6
rm -rf postProcessing processor* 0 log.* freerun-status freerun-started
for d in [0-9]*; do case "$d" in *[!0-9.e+-]*) ;; *) rm -rf "$d" ;; esac; done
touch freerun-started
status=0
step() { local name=$1; shift; "$@" > "log.$name" 2>&1 || { status=$?; echo "$name failed (exit $status), see $PWD/log.$name"; }; }
rm -rf constant/polyMesh
step blockMesh blockMesh
[ $status = 0 ] && step snappyHexMesh snappyHexMesh -overwrite
[ $status = 0 ] && step checkMesh checkMesh
# snappyHexMesh can miss a thin part without an error: each part's patch needs 200 faces
if [ $status = 0 ]; then
  for p in hull sail upper_rudder stbd_sternplane lower_rudder port_sternplane; do
    n=$(awk -v p="$p" '$1 == p {f = 1} f && $1 == "nFaces" {gsub(";", "", $2); print $2; exit}' constant/polyMesh/boundary)
    if [ -z "$n" ] || [ "$n" -lt 200 ]; then echo "snappyHexMesh missed part $p (${n:-no} faces)" | tee -a log.partCheck; status=3; fi
  done
fi
cp -r initial 0
[ $status = 0 ] && step simpleFoam simpleFoam
echo "case_id=$case_id exit=$status" > freerun-status
exit $status
