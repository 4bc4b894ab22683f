#!/usr/bin/env bash
# freerun: install dependencies (Debian packages only), build, and run.
#
#   bash setup.sh run     install, build, run the main job (BB2's quick pipeline, CFD to report)
#   bash setup.sh test    install, build, run the test suite (what CI runs)
#   bash setup.sh build   install and build only
#   bash setup.sh deps    install the Debian packages only
#
# Idempotent: packages already present are not reinstalled; the build is incremental.
# Runs as root or through sudo. Environment: BUILD_DIR (default build), JOBS (default nproc).
set -euo pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
cd "$here"
mode="${1:-build}"
build_dir="${BUILD_DIR:-build}"
jobs="${JOBS:-$(nproc)}"

# One list, used by CI and by users. OpenFOAM v1912 (Debian package openfoam, with Open
# MPI) is the issue-8 backend and its CI test; installed without its Recommends (the 57 MB
# of tutorials). FREERUN_WITH_OPENFOAM=0 leaves it out (its tests then skip).
packages=(
  g++ cmake make pkg-config
  libeigen3-dev libceres-dev libsundials-dev nlohmann-json3-dev libcli11-dev
  libgtest-dev libgmock-dev libbenchmark-dev libhypre-dev
  gmsh       # the propeller passage mesh (freerun propeller open-water)
  chromium   # headless browser for the report test
)
if [[ "${FREERUN_WITH_OPENFOAM:-1}" == 1 ]]; then packages+=(openfoam openmpi-bin); fi

install_deps() {
  local missing=()
  for p in "${packages[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  if ((${#missing[@]} == 0)); then
    echo "setup: all ${#packages[@]} Debian packages present"
    return
  fi
  local sudo=""
  if [[ $(id -u) -ne 0 ]]; then
    command -v sudo >/dev/null || { echo "setup: need root or sudo to install: ${missing[*]}" >&2; exit 1; }
    sudo="sudo"
  fi
  echo "setup: installing ${missing[*]}"
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
}

build() {
  cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE=Release -DFREERUN_BUILD_TESTS=ON -DFREERUN_BUILD_BENCH=ON
  cmake --build "$build_dir" -j "$jobs"
}

case "$mode" in
  deps)  install_deps ;;
  build) install_deps; build ;;
  run)   install_deps; build
         # the main job: BB2's quick pipeline (captive CFD campaign on the coarse mesh ->
         # identification -> fast-model turns and zig-zag with bands -> CFD free runs of
         # the 20 and 30 deg turns -> reports against MARIN), about 17 minutes on 2 cores, build included;
         # a rerun skips what is up to date. FREERUN_MAIN=fast runs only the fast model's
         # BB2 turns and zig-zag with the vehicle's coefficient set, the CFD-identified one (seconds).
         if [ "${FREERUN_MAIN:-pipeline}" = fast ]; then
           "$build_dir/freerun" simulate cases/bb2/vehicle.json \
             cases/bb2/manoeuvres/turn-port-20.json cases/bb2/manoeuvres/turn-port-30.json \
             cases/bb2/manoeuvres/zigzag-20-20.json -o out/bb2
         else
           OMP_NUM_THREADS=1 "$build_dir/freerun" pipeline cases/bb2/pipeline.json --level quick -o out/bb2-quick
         fi ;;
  test)  install_deps; build; ctest --test-dir "$build_dir" --output-on-failure -j "$jobs" --timeout 900 ;;
  *) echo "usage: bash setup.sh [deps|build|run|test]" >&2; exit 2 ;;
esac
