#!/bin/sh
# The level study behind docs/validation/unstructured-mms.md (not in CI): the
# convection-diffusion MMS of tests/cfd/unstructured_mms_test.cpp on four levels (4 / 8 /
# 16 / 32 bricks a side; about 10 minutes on one core), each correction alone and the
# Gauss gradient (three levels), and the Navier-Stokes MMS on triangles and perturbed
# quadrilaterals (16 / 32). Writes the printed tables to OUT (default
# results/unstructured-mms/levels.txt).
#   bench/cfd/unstructured_mms.sh [BUILD_DIR] [OUT]
set -e
BUILD=${1:-build}
OUT=${2:-results/unstructured-mms/levels.txt}
mkdir -p "$(dirname "$OUT")"
T="$BUILD/tests/cfd/cfd_tests"
{
  echo "# freerun $(git describe --always --dirty 2>/dev/null || echo unknown), $(date -u +%Y-%m-%dT%H:%MZ), OMP_NUM_THREADS=1"
  echo "## convection-diffusion, 4 / 8 / 16 / 32"
  UNSTRUCTURED_MMS_LEVELS=4 OMP_NUM_THREADS=1 "$T" --gtest_filter='UnstructuredMms.*ConvergeAtSecondOrder' | grep -E 'uncorrected|corrected|Failure|actual'
  echo "## each correction alone, Gauss gradient, linear convection, 4 / 8 / 16"
  OMP_NUM_THREADS=1 "$T" --gtest_also_run_disabled_tests --gtest_filter='UnstructuredMms.DISABLED_EachCorrectionAlone' | grep -vE '^\[|^Running|^Note|^$'
  echo "## Navier-Stokes, 16 / 32"
  OMP_NUM_THREADS=1 "$T" --gtest_also_run_disabled_tests --gtest_filter='UnstructuredMms.DISABLED_NavierStokes' | grep 'Navier-Stokes'
  echo "## Poiseuille on prism layers, 4 / 8 / 16"
  OMP_NUM_THREADS=1 "$T" --gtest_also_run_disabled_tests --gtest_filter='UnstructuredMms.DISABLED_PoiseuilleOnPrismLayers' | grep 'Poiseuille,'
} > "$OUT" 2>&1 || true
cat "$OUT"
