#!/usr/bin/env bash
# Builds the libFuzzer target fuzz_gl_calls with clang (ASan + UBSan, its own
# build folder) and fuzzes fixedgl's GL entry points for a bounded time,
# starting from the seed corpus in tests/fuzz/corpus.
#
#   tests/fuzz/run.sh [SECONDS]        default 60 (or $FUZZ_TIME)
#
# Environment: FUZZ_BUILD_DIR (default <repo>/build-fuzz), FUZZ_JOBS (build
# parallelism, default nproc), FUZZ_ARGS (extra libFuzzer flags).
# Prints the number of executions; on a crash, prints the report and the input
# that caused it (saved under $FUZZ_BUILD_DIR/artifacts) and exits non-zero.
# Inputs the fuzzer finds interesting go to $FUZZ_BUILD_DIR/corpus, never into
# the repository.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
seconds=${1:-${FUZZ_TIME:-60}}
build=${FUZZ_BUILD_DIR:-$root/build-fuzz}
jobs=${FUZZ_JOBS:-$(nproc)}

command -v clang++ >/dev/null || { echo "run.sh: clang++ not found (scripts/setup-debian.sh installs clang)" >&2; exit 2; }

generator=()
command -v ninja >/dev/null && generator=(-G Ninja)
cmake -S "$here/libfuzzer" -B "$build" "${generator[@]}" \
  -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=RelWithDebInfo >/dev/null
cmake --build "$build" --target fuzz_gl_calls -j "$jobs"

mkdir -p "$build/corpus" "$build/artifacts"
log="$build/fuzz.log"
export ASAN_OPTIONS=${ASAN_OPTIONS:-abort_on_error=1:detect_leaks=1:allocator_may_return_null=0}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
echo "== fuzzing fixedgl for ${seconds}s (log: $log)"
set +e
# shellcheck disable=SC2086
"$build/bin/fuzz_gl_calls" -max_total_time="$seconds" -print_final_stats=1 \
  -timeout=25 -rss_limit_mb=3072 -artifact_prefix="$build/artifacts/" ${FUZZ_ARGS:-} \
  "$build/corpus" "$here/corpus" >"$log" 2>&1
status=$?
set -e

execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
rate=$(sed -n 's/^stat::average_exec_per_sec: *//p' "$log" | tail -1)
cov=$(grep -o 'cov: [0-9]*' "$log" | tail -1 || true)
echo "executions: ${execs:-?} (${rate:-?}/s), ${cov:-cov: ?}, corpus $(find "$build/corpus" -type f | wc -l) inputs"
if [[ $status -ne 0 ]] || grep -q -E '^==[0-9]+==ERROR|runtime error:|^SUMMARY: ' "$log"; then
  echo "== fuzz_gl_calls found a crash (exit status $status):" >&2
  grep -E -A40 '^==[0-9]+==ERROR|runtime error:|deadly signal|Timeout|out-of-memory' "$log" | head -80 >&2
  grep -E 'Test unit written to' "$log" >&2 || true
  echo "reproduce: $build/bin/fuzz_gl_calls <input>   (FUZZ_GL_TRACE=1 prints the decoded commands)" >&2
  exit 1
fi
echo "== no crash"
