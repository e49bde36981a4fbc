#!/usr/bin/env bash
# Tests of the GLUT's window back end (FIXEDGL_GLUT_BACKEND=window) on a private
# Xvfb server, started here and killed on every exit path.
#
#   window_test.sh screenshot OUT XTOOL PROG TITLE [MESA_LIB_DIR]
#       PROG (a static teaching program) runs headless, then in a window: the
#       window's pixels, read back from the X server, must equal its headless
#       frame; after an X resize to 320x200 they must equal the headless frame
#       at FIXEDGL_GLUT_SIZE=320x200. The window manager's close ends the
#       program with status 0 (freeglut's default).
#   window_test.sh keys OUT XTOOL PROG TITLE
#       PROG is robot_arm: keys sent to its window turn the arm; the window must
#       equal the headless frame of the same keys from an event script; Escape
#       (the program's exit(0) in its keyboard callback) ends it.
#   window_test.sh input OUT XTOOL PROG
#       PROG is glut_window_input (logs its callbacks): pointer, buttons, wheel,
#       keys with modifiers, special keys, an X resize and the close reach the
#       right callbacks with GLUT's codes; glutMainLoop returns on close.
# XTOOL is fixedgl_glut_xtool (shim/glut/tools/glut_xtool.cpp): it finds, drives,
# photographs (XGetImage) and compares.
#
# Exit 77 (CTest's SKIP_RETURN_CODE) only when Xvfb is not installed.
set -euo pipefail
mode=$1 out=$2 tool=$3
shift 3
command -v Xvfb >/dev/null || { echo "Xvfb is not installed (Debian: xvfb): skipped"; exit 77; }

rm -rf "$out"
mkdir -p "$out"
xvfb_pid='' prog_pid=''
cleanup() {
  [[ -n $prog_pid ]] && kill "$prog_pid" 2>/dev/null || true
  [[ -n $xvfb_pid ]] && kill "$xvfb_pid" 2>/dev/null || true
  wait 2>/dev/null || true
}
trap cleanup EXIT
fail() {
  echo "FAIL: $*" >&2
  for f in "$out"/*.log; do [[ -s $f ]] && { echo "--- $f" >&2; tail -n 40 "$f" >&2; }; done
  exit 1
}

# -displayfd: the server picks a free display number and writes it once it accepts connections.
# timeout: neither the server nor a program outlives the test even if this script is killed.
timeout 120 Xvfb -displayfd 3 -screen 0 1024x768x24 -nolisten tcp 3>"$out/display" 2>"$out/xvfb.log" &
xvfb_pid=$!
for _ in $(seq 800); do
  [[ -s $out/display ]] && break
  kill -0 "$xvfb_pid" 2>/dev/null || fail "Xvfb did not start"
  sleep 0.025
done
[[ -s $out/display ]] || fail "Xvfb gave no display number"
export DISPLAY=:$(tr -dc 0-9 <"$out/display")
unset FIXEDGL_GLUT_BACKEND FIXEDGL_GLUT_FRAMES FIXEDGL_GLUT_OUTPUT FIXEDGL_GLUT_SIZE FIXEDGL_GLUT_EVENTS
export FIXEDGL_GLUT_QUIET=1

# start_window PROG [ENV...]: the program in window mode, in the background; frames go to
# $out/window. The frame budget (3000 x 16 ms) is only a safety net: the test ends it first.
start_window() {
  local prog=$1
  shift
  timeout 90 env "$@" FIXEDGL_GLUT_BACKEND=window FIXEDGL_GLUT_OUTPUT="$out/window" FIXEDGL_GLUT_FRAMES=3000 \
    "$prog" >"$out/window.log" 2>&1 &
  prog_pid=$!
}

# expect_exit: the program must end by itself (close or exit), with status 0, well before its frame budget.
expect_exit() {
  local rc=0
  for _ in $(seq 800); do
    kill -0 "$prog_pid" 2>/dev/null || break
    sleep 0.025
  done
  wait "$prog_pid" || rc=$?
  prog_pid=''
  [[ $rc -eq 0 ]] || fail "the program exited with $rc, expected 0"
  [[ ! -e $out/window/frame_2999.png ]] || fail "the program ran to its frame limit instead of ending on $1"
}

same() {  # same SHOT.png HEADLESS.png WHAT
  "$tool" compare "$1" "$2" >"$out/compare.log" 2>&1 || { cat "$out/compare.log"; fail "$3"; }
  cat "$out/compare.log"
}

case $mode in
  screenshot)
    prog=$1 title=$2 mesa=${3:-}
    envs=()
    [[ -n $mesa ]] && envs=(LD_LIBRARY_PATH="$mesa" GALLIUM_DRIVER=llvmpipe)
    env "${envs[@]}" FIXEDGL_GLUT_OUTPUT="$out/headless" FIXEDGL_GLUT_FRAMES=2 "$prog" >"$out/headless.log" 2>&1 ||
      fail "headless run"
    env "${envs[@]}" FIXEDGL_GLUT_OUTPUT="$out/headless-320x200" FIXEDGL_GLUT_SIZE=320x200 FIXEDGL_GLUT_FRAMES=2 \
      "$prog" >"$out/headless.log" 2>&1 || fail "headless run at 320x200"
    start_window "$prog" "${envs[@]}"
    # frame_0002.png is written after frame 2 was put to the server (synchronously).
    "$tool" wait-file "$out/window/frame_0002.png" 20000 || fail "no window frames"
    "$tool" shot "$title" "$out/shot.png" || fail "screenshot"
    same "$out/shot.png" "$out/headless/frame_0001.png" "the window differs from the headless frame"
    "$tool" resize "$title" 320 200 || fail "resize"
    "$tool" wait-frame "$out/window" 320 200 20000 || fail "the resize did not reach the GLUT"
    "$tool" wait-frames "$out/window" 1 20000 || fail "no frame after the resize"
    "$tool" shot "$title" "$out/shot-320x200.png" || fail "screenshot after resize"
    same "$out/shot-320x200.png" "$out/headless-320x200/frame_0001.png" \
      "the resized window differs from the headless 320x200 frame"
    "$tool" close "$title" || fail "close"
    expect_exit "the window close"
    ;;
  keys)
    prog=$1 title=$2
    printf 'frame 1 key s\nframe 1 key s\nframe 1 key e\nframe 1 key e\nframe 1 key shift+E\n' >"$out/keys.events"
    FIXEDGL_GLUT_OUTPUT="$out/headless" FIXEDGL_GLUT_FRAMES=3 FIXEDGL_GLUT_EVENTS="$out/keys.events" \
      "$prog" >"$out/headless.log" 2>&1 || fail "headless run"
    start_window "$prog"
    "$tool" wait-file "$out/window/frame_0001.png" 20000 || fail "no window frames"
    for k in s s e e shift+E; do "$tool" key "$title" "$k" || fail "key $k"; done
    "$tool" wait-frames "$out/window" 3 20000 || fail "no frames after the keys"
    "$tool" shot "$title" "$out/shot.png" || fail "screenshot"
    same "$out/shot.png" "$out/headless/frame_0002.png" \
      "the window after the keys differs from the headless frame of the same keys"
    "$tool" key "$title" Escape || fail "key Escape"
    expect_exit "Escape"
    ;;
  input)
    prog=$1 title=fixedgl-input
    timeout 90 env FIXEDGL_GLUT_BACKEND=window "$prog" >"$out/input.log" 2>&1 &
    prog_pid=$!
    "$tool" wait "$title" 20000 || fail "no window"
    t() { "$tool" "$@" || fail "xtool $*"; }
    t motion $title 10 20
    t click $title 1 15 25
    t key $title a
    t key $title shift+b
    t key $title ctrl+c
    t key $title alt+x
    t key $title Escape
    t key $title F1
    t key $title shift+Up
    t click $title 4 5 5
    t click $title 3 5 6
    t resize $title 240 180
    t close $title
    # No frame limit here: the close alone must end the main loop.
    for _ in $(seq 800); do
      kill -0 "$prog_pid" 2>/dev/null || break
      sleep 0.025
    done
    rc=0
    wait "$prog_pid" || rc=$?
    prog_pid=''
    [[ $rc -eq 0 ]] || fail "exit status $rc"
    # The expected log: callback, then the arguments (key: code, modifiers, x, y).
    expected=(
      "reshape 200 150 0 0" "passive 10 20 0 0" "passive 15 25 0 0" "mouse 0 0 15 25" "mouse 0 1 15 25"
      "key 97 0 15 25" "keyup 97 0 15 25" "key 66 1 15 25" "keyup 66 1 15 25" "key 3 2 15 25" "keyup 3 2 15 25"
      "key 120 4 15 25" "keyup 120 4 15 25" "key 27 0 15 25" "keyup 27 0 15 25"
      "special 1 0 15 25" "specialup 1 0 15 25" "special 101 1 15 25" "specialup 101 1 15 25"
      "passive 5 5 0 0" "mouse 3 0 5 5" "mouse 3 1 5 5" "passive 5 6 0 0" "mouse 2 0 5 6" "mouse 2 1 5 6"
      "reshape 240 180 0 0" "close 1 0 0 0" "returned 0 0 0 0")
    printf '%s\n' "${expected[@]}" >"$out/expected.log"
    diff -u "$out/expected.log" "$out/input.log" || fail "the callbacks differ from the expected log"
    echo "all ${#expected[@]} callbacks as expected"
    ;;
  *)
    echo "usage: window_test.sh screenshot|keys|input OUT XTOOL ..." >&2
    exit 2
    ;;
esac
