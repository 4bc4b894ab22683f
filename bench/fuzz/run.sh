#!/bin/sh
# Run every fuzz target of bench/fuzz for SECONDS each (default 300), from the seed corpus,
# in a clang build with FREERUN_FUZZ=ON (BUILD, default build-fuzz). New inputs go to
# $WORK/<target>/corpus, crashes to $WORK/<target>/ (WORK default /tmp/freerun-fuzz);
# the last lines of each log give the executions run. Outside CI.
#
#   CC=clang-14 CXX=clang++-14 cmake -S . -B build-fuzz -DFREERUN_FUZZ=ON -DFREERUN_BUILD_TESTS=OFF \
#       -DCMAKE_BUILD_TYPE=RelWithDebInfo
#   cmake --build build-fuzz -j 2 --target fuzz_json_loaders_fuzz fuzz_record_csv_fuzz fuzz_polymesh_fuzz fuzz_gmsh_fuzz
#   bench/fuzz/run.sh 300
set -eu
seconds=${1:-300}
src=$(cd "$(dirname "$0")/../.." && pwd)
build=${BUILD:-$src/build-fuzz}
work=${WORK:-/tmp/freerun-fuzz}
status=0
for t in json_loaders record_csv polymesh gmsh; do
  mkdir -p "$work/$t/corpus"
  bin=$(find "$build" -name "fuzz_${t}_fuzz" -type f | head -n 1)
  [ -x "$bin" ] || { echo "no fuzz_${t}_fuzz in $build"; exit 2; }
  echo "== $t: $seconds s"
  (cd "$work/$t" && "$bin" -max_total_time="$seconds" -max_len=131072 -timeout=10 -rss_limit_mb=2048 \
      -artifact_prefix="$work/$t/" corpus "$src/bench/fuzz/corpus/$t" >"$work/$t/log" 2>&1) || status=1
  grep -E "^#[0-9]+.*(DONE|pulse|NEW)" "$work/$t/log" | tail -n 1
  grep -E "ERROR|SUMMARY|crash-|leak-|timeout-" "$work/$t/log" | head -n 5 || true
done
exit $status
