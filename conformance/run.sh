#!/usr/bin/env bash
# The conformance suite, end to end ("the main job"):
#   configure + build the project if needed, run every scene against OSMesa/llvmpipe
#   (ctest label "conformance", in parallel), write the report, print the summary.
#
#   conformance/run.sh                 # build dir: ./build (or $FIXEDGL_BUILD_DIR)
#   JOBS=4 conformance/run.sh          # parallel scenes (default: nproc)
#   conformance/run.sh -R light_       # extra arguments go to ctest (here: only light_* scenes)
#
# Environment: FIXEDGL_BUILD_DIR, JOBS, CONF_REPS (timed repetitions), CONF_SOFTPIPE=0
# (skip the softpipe second opinion). Exit status: 0 all scenes pass, 1 some fail,
# 2 the build or the harness failed, 3 the fixedgl side is missing.
set -uo pipefail

here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
root=$(dirname "$here")
build=${FIXEDGL_BUILD_DIR:-$root/build}
jobs=${JOBS:-$(nproc 2>/dev/null || echo 2)}
export GALLIUM_DRIVER=llvmpipe  # the reference; conf_check sets it per child as well

say() { printf 'conformance: %s\n' "$*"; }

for tool in cmake ctest; do
  command -v "$tool" >/dev/null || { say "'$tool' not found (Debian: apt-get install cmake)"; exit 2; }
done

standalone=0
if [ -f "$build/CMakeCache.txt" ] && grep -q "^CMAKE_HOME_DIRECTORY:INTERNAL=$here\$" "$build/CMakeCache.txt"; then
  standalone=1  # a build of conformance/ alone
else
  type_arg=()
  [ -f "$build/CMakeCache.txt" ] || type_arg=(-DCMAKE_BUILD_TYPE=RelWithDebInfo)
  say "configuring $build"
  if ! cmake -S "$root" -B "$build" "${type_arg[@]}"; then
    say "configuring the whole project failed (see above)."
    build="$build-conformance"
    say "falling back to the harness alone in $build (reference side only, every scene will SKIP)"
    cmake -S "$here" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo || { say "configure failed"; exit 2; }
    standalone=1
  fi
fi

say "building ($jobs jobs)"
if ! cmake --build "$build" -j "$jobs"; then
  say "build failed (see above)"
  exit 2
fi

testdir="$build"
[ "$standalone" = 1 ] || testdir="$build/conformance"
if [ ! -f "$testdir/scenes.list" ]; then
  say "$testdir/scenes.list is missing: the conformance suite was not configured."
  say "It needs libosmesa6-dev and libopenimageio-dev, and FIXEDGL_BUILD_CONFORMANCE=ON (see the cmake output)."
  exit 2
fi
side=$(cat "$testdir/fixedgl_side.txt" 2>/dev/null || echo none)
if [ "$side" = none ]; then
  say "*** the fixedgl side is NOT BUILT: there is no CMake target 'fixedgl_osmesa' ***"
  say "*** only OSMesa (llvmpipe, softpipe) is rendered; every scene reports SKIP   ***"
fi

log="$testdir/conformance-ctest.log"
say "running $(grep -c . "$testdir/scenes.list") scenes with ctest -j $jobs (full log: $log)"
ctest --test-dir "$testdir" -L conformance -j "$jobs" -V "$@" >"$log" 2>&1 &
ctest_pid=$!
# one progress line per scene, as they finish
tail -n +1 -f "$log" --pid "$ctest_pid" 2>/dev/null | sed -u -n 's/^[0-9]*: \(\[conf\] .*\)$/\1/p'
wait "$ctest_pid"
rc=$?

summary="$here/report/summary.txt"
report_dir=$(sed -n 's/^CONFORMANCE_REPORT_DIR:PATH=//p' "$build/CMakeCache.txt")
[ -n "$report_dir" ] && summary="$report_dir/summary.txt"
echo
if [ -f "$summary" ]; then
  sed -n 's/^summary=/conformance: /p' "$summary"
  sed -n 's/^deviation_summary=/conformance: /p' "$summary"
  sed -n 's/^hard_summary=/conformance: /p' "$summary"
  say "report: $(dirname "$summary")/index.html  (and REPORT.md)"
else
  say "no report was written (see $log)"
  exit 2
fi
if [ "$side" = none ]; then
  exit 3
fi
if [ "$rc" -ne 0 ]; then
  say "some scenes FAILED (ctest exit $rc); failing tests:"
  sed -n 's/^[[:space:]]*[0-9]* - \(conformance\.[^ ]*\) .*/  \1/p' "$log"
  exit 1
fi
exit 0
