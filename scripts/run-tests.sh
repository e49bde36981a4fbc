#!/usr/bin/env bash
# Builds fixedgl twice (release, and ASan+UBSan) and runs the whole test suite in both.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
jobs=$(nproc)
run() {
  local dir=$1; shift
  cmake -S "$root" -B "$root/$dir" -G Ninja "$@" >/dev/null
  cmake --build "$root/$dir" -j "$jobs"
  (cd "$root/$dir" && ctest --output-on-failure -j "$jobs")
}
echo "== release build"
run build -DCMAKE_BUILD_TYPE=RelWithDebInfo
echo "== sanitizer build (AddressSanitizer + UndefinedBehaviorSanitizer)"
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
export LSAN_OPTIONS=suppressions=$root/tests/lsan.supp:print_suppressions=0
# Under the sanitizers the conformance scenes check fixedgl's memory safety, not
# speed or the second opinion: one timed repetition, no softpipe run.
export CONF_SOFTPIPE=0 CONF_REPS=1 CONF_MIN_TIME_MS=0
run build-asan -DCMAKE_BUILD_TYPE=Debug -DFIXEDGL_SANITIZE=ON -DFIXEDGL_BUILD_BENCH=OFF
echo "== bounded fuzz run (libFuzzer over fixedgl's GL entry points, clang ASan+UBSan)"
unset ASAN_OPTIONS UBSAN_OPTIONS
"$root/tests/fuzz/run.sh" "${FUZZ_TIME:-60}"
