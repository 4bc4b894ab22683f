#!/usr/bin/env bash
# Issue 4 and 24 benchmark: OpenFOAM's simpleFoam beside freerun's own solver on the same SUBOFF
# polyMesh, with the same model (k-omega SST) and equivalent schemes (Gauss linear
# gradients, linear-upwind U, upwind k and omega, non-orthogonal correction): both drags,
# the wall time each needs to bring the drag within 0.1 % of its final value (and keep it
# there), cell-iterations per second per core, and peak memory per cell (/usr/bin/time -v).
#
#   bash bench/openfoam/simplefoam_vs_freerun.sh [LEVEL] [OUT] [REPORT]
#       LEVEL   coarse | medium (default) | fine
#       OUT     scratch directory (default /tmp/freerun-bench-openfoam)
#       REPORT  markdown written at the end (default OUT/benchmark-simplefoam.md)
#   environment (optional): MESH_SPEC (default cases/suboff/cfd-mesh.json), SPEED_MPS
#       (default 3.046, 5.92 kn), for the same comparison on another mesh or at another speed
#
# Needs: build/freerun (cmake --build build), OpenFOAM v1912 (setup.sh installs it),
# /usr/bin/time (Debian package time). Both solvers run on one core (OMP_NUM_THREADS=1,
# serial simpleFoam) one after the other, so the ratio is per core and per same machine
# load. The OpenFOAM case is the one `freerun cfd captive --engine openfoam` writes for a
# straight tow (bench/openfoam/tow-programme.json) with the settings of
# bench/openfoam/openfoam-settings.json; the freerun case is bench/openfoam/native-tow.json
# with the mesh level of the command line: `freestream` far field, the `standard` SST wall
# treatment (OpenFOAM's case has omegaWallFunction), and SIMPLE relaxation U 0.9, p 0.1, k and
# omega 0.7, the recommended steady setting (results/openfoam-crosscheck/
# benchmark-simplefoam-17.99kn.md: at 0.7 / 0.3 / 0.5 the drag needs over twice the
# iterations). Both codes run 1500 iterations at most. The issue 24 reports use
# MESH_SPEC=cases/suboff/cfd-mesh-wall-top-speed.json at SPEED_MPS 3.046 and 9.255.
set -u
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
root="$(cd "$here/../.." && pwd)"
level="${1:-medium}"
out="${2:-/tmp/freerun-bench-openfoam}"
report="${3:-$out/benchmark-simplefoam.md}"
freerun="${FREERUN:-$root/build/freerun}"
export WM_PROJECT_DIR="${WM_PROJECT_DIR:-/usr/share/openfoam}"
export OMP_NUM_THREADS=1
[ -x "$freerun" ] || { echo "no $freerun: build first" >&2; exit 2; }
command -v simpleFoam >/dev/null || { echo "simpleFoam not found: install the Debian package openfoam" >&2; exit 2; }
[ -x /usr/bin/time ] || { echo "/usr/bin/time not found: install the Debian package time" >&2; exit 2; }
rm -rf "$out"; mkdir -p "$out"
mesh_spec="$(realpath "${MESH_SPEC:-$root/cases/suboff/cfd-mesh.json}")"
speed="${SPEED_MPS:-3.046}"
sed "s#\"speed_mps\": 3.046#\"speed_mps\": $speed#" "$here/tow-programme.json" > "$out/tow-programme.json"

# 1. the OpenFOAM case (polyMesh from freerun's mesher) and the same mesh for freerun
"$freerun" cfd captive "$out/tow-programme.json" --engine openfoam --vehicle "$root/cases/suboff/vehicle.json" \
  --mesh "$mesh_spec" --level "$level" --settings "$here/openfoam-settings.json" \
  --write-only -o "$out/openfoam" > "$out/write.log" || { cat "$out/write.log"; exit 2; }
case_dir="$out/openfoam/cases/tow"
cells=$(grep -m1 -o '"cells": [0-9]*' "$case_dir/case.json" | grep -o '[0-9]*$')
sed "s#@MESH_SPEC@#$mesh_spec#; s#@LEVEL@#$level#; s#@OUT@#$out/native#; s#\"speed_mps\": 3.046#\"speed_mps\": $speed#" \
  "$here/native-tow.json" > "$out/native-tow.json"

# 2. simpleFoam
/usr/bin/time -v bash "$case_dir/run.sh" > "$out/openfoam.log" 2> "$out/openfoam.time"
of_status=$(cat "$case_dir/freerun-status" 2>/dev/null || echo "no status")
# 3. freerun
/usr/bin/time -v "$freerun" cfd run "$out/native-tow.json" > "$out/native.log" 2> "$out/native.time"
nat_rc=$?

peak_kb() { grep "Maximum resident set size" "$1" | grep -o '[0-9]*$'; }
wall_s() { grep "Elapsed (wall clock)" "$1" | awk '{print $NF}' | awk -F: '{ s = 0; for (i = 1; i <= NF; ++i) s = 60 * s + $i; print s }'; }
cpu_s() { awk -F': ' '/User time|System time/ { s += $2 } END { print s }' "$1"; }

# drag history (body X, N, positive = resistance) per iteration -> converged iteration:
# the first iteration after which every value stays within 0.1 % of the last one
conv_iter() { awk -v tol=0.001 '{ it[NR] = $1; d[NR] = $2 } END {
  if (NR == 0) { print "nan nan nan"; exit } last = d[NR]; k = NR;
  for (i = NR; i >= 1; --i) { if (d[i] - last > tol * last || last - d[i] > tol * last) break; k = i }
  print it[k], it[NR], last }'; }
# peak-to-peak drag over the last 500 iterations, % of the final value (a force oscillation
# such as the far_field condition's flux switching shows here)
swing() { tail -n 500 | awk '{ if (NR == 1 || $2 > hi) hi = $2; if (NR == 1 || $2 < lo) lo = $2; last = $2 }
  END { if (NR > 0 && last > 0) printf "%.3f", 100 * (hi - lo) / last; else print "nan" }'; }
# OpenFOAM: force.dat mesh x (drag) of the wedge times 360 / wedge angle
wedge=$(grep -o '"wedge_angle_deg": [0-9.e+-]*' "$case_dir/case.json" | grep -o '[0-9.e+-]*$')
scale=$(awk -v a="$wedge" 'BEGIN { print (a > 0 ? 360 / a : 1) }')
of_drag_history() { grep -v '^#' "$case_dir"/postProcessing/forces/0/force.dat 2>/dev/null | tr -d '()' |
  awk -v s="$scale" '{ print $1, $2 * s }'; }
of_conv=$(of_drag_history | conv_iter)
of_swing=$(of_drag_history | swing)
# the ExecutionTime of simpleFoam at an iteration
of_time_at() { awk -v n="$1" '/^Time = / { t = $3 } /^ExecutionTime/ { if (t == n) { print $3; exit } }' "$case_dir/log.simpleFoam"; }
read -r of_it of_last of_drag <<< "$of_conv"
of_t_conv=$(of_time_at "$of_it"); of_t_all=$(of_time_at "$of_last")
# freerun: forces.csv, hull_total_X_N (body axes, negative = resistance)
nat_csv="$out/native/forces.csv"
col=$(head -1 "$nat_csv" 2>/dev/null | tr ',' '\n' | grep -n '^hull_total_X_N$' | cut -d: -f1)
nat_conv=$( [ -n "$col" ] && tail -n +2 "$nat_csv" | awk -F, -v c="$col" '{ print $1, -$c }' | conv_iter || echo "nan nan nan")
nat_swing=$( [ -n "$col" ] && tail -n +2 "$nat_csv" | awk -F, -v c="$col" '{ print $1, -$c }' | swing || echo "nan")
read -r nat_it nat_last nat_drag <<< "$nat_conv"
nat_wall=$(wall_s "$out/native.time"); of_wall=$(wall_s "$out/openfoam.time")
nat_cpu=$(cpu_s "$out/native.time"); of_cpu=$(cpu_s "$out/openfoam.time")
# freerun has no per-iteration clock: time to converge = CPU x (converged iteration / iterations)
nat_t_conv=$(awk -v w="$nat_cpu" -v a="$nat_it" -v b="$nat_last" 'BEGIN { if (b > 0) print w * a / b; else print "nan" }')
if [ "$nat_rc" != 0 ]; then nat_drag="n/a (diverged)"; nat_it="n/a"; nat_t_conv="n/a"; fi
# settled only if it held for the last 100 iterations at least
if [ "$nat_it" != n/a ] && [ "$nat_it" -gt $((nat_last - 100)) ]; then nat_it="not reached in $nat_last"; nat_t_conv="n/a"; fi
if [ "$of_it" -gt $((of_last - 100)) ]; then of_it="not reached in $of_last"; of_t_conv="n/a"; fi
of_kb=$(peak_kb "$out/openfoam.time"); nat_kb=$(peak_kb "$out/native.time")

{
  echo "# SUBOFF $level: simpleFoam (OpenFOAM v1912) beside freerun cfd run"
  echo
  echo "Written by bench/openfoam/simplefoam_vs_freerun.sh on $(date -u '+%Y-%m-%d %H:%M UTC'), $(nproc --all) cores"
  echo "(load average $(cut -d' ' -f1-3 /proc/loadavg) at the end: other jobs share the machine, so CPU times are the measure),"
  echo "freerun $("$freerun" --version), one core each (serial simpleFoam, OMP_NUM_THREADS=1)."
  echo "Same polyMesh ($cells cells, wedge of $wedge deg, from freerun's mesher, $(basename "$mesh_spec")), $speed m/s, k-omega SST."
  echo
  echo "| | simpleFoam | freerun |"
  echo "|---|---|---|"
  echo "| run status | $of_status | exit $nat_rc: $(tail -1 "$out/native.log" | cut -c1-160) |"
  echo "| drag at the end, N | $of_drag | $nat_drag |"
  echo "| iterations run | $of_last | $nat_last |"
  echo "| iteration from which the drag stays within 0.1 % of its final value | $of_it | $nat_it |"
  echo "| drag peak to peak over the last 500 iterations, % of the final drag | $of_swing | $nat_swing |"
  echo "| CPU time to that iteration, s | $of_t_conv (simpleFoam ExecutionTime) | $nat_t_conv (CPU x fraction of iterations) |"
  echo "| CPU time (user + system) of the whole run, s | $of_cpu | $nat_cpu |"
  echo "| wall time of the whole run, s (machine shared, see the note) | $of_wall | $nat_wall |"
  echo "| cell-iterations per CPU second (one core) | $(awk -v c="$cells" -v n="$of_last" -v t="$of_t_all" 'BEGIN { if (t > 0) printf "%.3g", c * n / t; else print "nan" }') | $(awk -v c="$cells" -v n="$nat_last" -v t="$nat_cpu" 'BEGIN { if (t > 0 && n > 0) printf "%.3g", c * n / t; else print "nan" }') |"
  echo "| peak memory (max RSS), MB | $(awk -v k="$of_kb" 'BEGIN { printf "%.1f", k / 1024 }') | $(awk -v k="$nat_kb" 'BEGIN { printf "%.1f", k / 1024 }') |"
  echo "| peak memory per cell, kB | $(awk -v k="$of_kb" -v c="$cells" 'BEGIN { printf "%.2f", k / c }') | $(awk -v k="$nat_kb" -v c="$cells" 'BEGIN { printf "%.2f", k / c }') |"
  echo
  echo "Drag difference (freerun - simpleFoam) / simpleFoam: $(awk -v a="$nat_drag" -v b="$of_drag" 'BEGIN { if (a == a + 0 && b > 0) printf "%.2f %%", 100 * (a - b) / b; else print "n/a (no freerun drag)" }')."
  echo "CPU time to the settled drag, simpleFoam / freerun: $(awk -v a="$of_t_conv" -v b="$nat_t_conv" 'BEGIN { if (a == a + 0 && b == b + 0 && b > 0) printf "%.2f", a / b; else print "n/a" }') (above 1: freerun faster)."
  echo "simpleFoam's cell-iterations per CPU second use its own ExecutionTime of all iterations (solver loop only);"
  echo "freerun's use the CPU time of the whole process (mesh generation included)."
  echo "Peak memory includes each program's fixed footprint (libraries, MPI for simpleFoam), which dominates on small meshes."
} > "$report"
cat "$report"
