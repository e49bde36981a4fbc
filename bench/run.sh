#!/usr/bin/env bash
# Builds fixedgl_bench if needed and runs it: fixedgl, llvmpipe and softpipe on
# the same scenes in one process, interleaved; writes bench/results.md.
#
#   bench/run.sh                                   # default run (about 1 minute on 2 cores)
#   bench/run.sh --benchmark_filter='tiny_tris'    # extra arguments go to fixedgl_bench
#   bench/run.sh --benchmark_repetitions=15        # more repetitions: tighter medians
#   bench/run.sh --fgl_no_softpipe                 # leave softpipe out
#   bench/run.sh --fgl_check_only                  # pixel comparison only, no timing
#
# Environment: FIXEDGL_BENCH_BUILD_DIR (default ./build-bench, configured as a
# Release build without tests or conformance the first time), BENCH_OUT
# (default bench/results.md). GALLIUM_DRIVER is ignored: the program selects
# llvmpipe and softpipe itself. LP_NUM_THREADS is passed through to llvmpipe.
set -euo pipefail

here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
root=$(dirname "$here")
build=${FIXEDGL_BENCH_BUILD_DIR:-$root/build-bench}
out=${BENCH_OUT:-$here/results.md}

say() { printf 'bench: %s\n' "$*" >&2; }

if [ ! -f "$build/CMakeCache.txt" ]; then
  say "configuring $build (Release)"
  gen=()
  command -v ninja >/dev/null && gen=(-G Ninja)
  cmake -S "$root" -B "$build" "${gen[@]}" -DCMAKE_BUILD_TYPE=Release \
    -DFIXEDGL_BUILD_TESTS=OFF -DFIXEDGL_BUILD_CONFORMANCE=OFF -DFIXEDGL_BUILD_BENCH=ON >/dev/null
fi
type=$(sed -n 's/^CMAKE_BUILD_TYPE:[A-Z]*=//p' "$build/CMakeCache.txt")
case "$type" in
  Release|RelWithDebInfo) ;;
  *) say "warning: $build is a '$type' build; timings of an unoptimised fixedgl mean little" ;;
esac
say "building fixedgl_bench in $build"
log="$build/fixedgl_bench-build.log"
if ! cmake --build "$build" --target fixedgl_bench -j "$(nproc 2>/dev/null || echo 2)" >"$log" 2>&1; then
  cat "$log" >&2
  say "build failed"
  exit 2
fi

bin="$build/bin/fixedgl_bench"
say "running $bin $*"
source=$(git -C "$root" describe --always --dirty 2>/dev/null || echo unknown)
"$bin" --fgl_out="$out" --fgl_source="$source" "$@"
