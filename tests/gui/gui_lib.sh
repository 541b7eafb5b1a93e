# Shared helpers of the GUI tests; sourced by every test_*.sh. Usage in a test:
#   source "$(dirname "$0")/gui_lib.sh"; gui_init "$@"; need_display
# Arguments of every test: SLIDEVIEW_BINARY WORK_DIR.
set -uo pipefail

fail() {
  echo "FAIL: $*" >&2
  [ -n "${WORK:-}" ] && [ -f "$WORK/viewer.log" ] && { echo "--- viewer output:" >&2; cat "$WORK/viewer.log" >&2; }
  exit 1
}

note() { echo "$*"; }

gui_init() {
  SLIDEVIEW=${1:?usage: test_X.sh SLIDEVIEW_BINARY WORK_DIR}
  WORK=${2:?usage: test_X.sh SLIDEVIEW_BINARY WORK_DIR}
  GUI_DIR=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
  SRC=${SLV_SOURCE_DIR:-$(cd "$GUI_DIR/../.." && pwd)}
  [ -x "$SLIDEVIEW" ] || fail "no slideview binary at $SLIDEVIEW"
  rm -rf "$WORK" && mkdir -p "$WORK" || fail "cannot create $WORK"
  # Tcl drive scripts write their files here (slideview runs in the scene's folder).
  export SLV_GUI_OUT=$WORK
  VIEWER_PID=
  WM_PID=
  trap 'stop_viewer; stop_wm' EXIT
}

# Skip (77) without a display, unless the suite says GUI tests are required.
need_display() {
  local why=
  if [ -z "${DISPLAY:-}" ]; then
    why="DISPLAY is not set"
  elif ! xdotool getdisplaygeometry >/dev/null 2>&1; then
    why="cannot reach the X server on DISPLAY=$DISPLAY"
  fi
  local tool
  for tool in xdotool xprop import compare identify python3; do
    command -v "$tool" >/dev/null 2>&1 || why="${why:+$why; }$tool is not installed"
  done
  if [ -z "$why" ]; then
    start_wm
    return 0
  fi
  if [ "${SLV_GUI_REQUIRED:-0}" = 1 ]; then
    fail "$why, and SLV_GUI_REQUIRED=1 (run under xvfb-run -a, as scripts/test does)"
  fi
  echo "SKIP: $why (set SLV_GUI_REQUIRED=1 to make this a failure)"
  exit 77
}

# The id of the running window manager's check window, if one runs (EWMH: the root's
# _NET_SUPPORTING_WM_CHECK names a window that exists while the manager runs; the
# property can outlive a manager that was killed, hence the second look-up).
wm_running() {
  local id
  id=$(xprop -root _NET_SUPPORTING_WM_CHECK 2>/dev/null | grep -o '0x[0-9a-fA-F]*' | head -1)
  [ -n "$id" ] && xprop -id "$id" _NET_WM_NAME >/dev/null 2>&1
}

# A real window manager on the display, as users have one: decorations, placement by
# the manager, and expose events when windows are moved over one another. openbox is
# started when no manager runs yet (xvfb-run starts none) and ended with the test;
# SLV_GUI_WM=none runs the tests on the bare X server. With SLV_GUI_REQUIRED=1 a
# missing openbox is a failure, as a missing display is.
start_wm() {
  [ "${SLV_GUI_WM:-openbox}" = none ] && return 0
  wm_running && return 0
  if ! command -v openbox >/dev/null 2>&1; then
    [ "${SLV_GUI_REQUIRED:-0}" = 1 ] && fail "openbox is not installed, and SLV_GUI_REQUIRED=1 (scripts/setup installs it)"
    note "no openbox: the test runs without a window manager"
    return 0
  fi
  # Now and then openbox cannot open a display that xdotool just reached ("Failed to
  # open the display", seen at the start of an xvfb-run on the loaded machine): it is
  # tried up to five times.
  local attempt t
  for attempt in 1 2 3 4 5; do
    openbox --sm-disable >"$WORK/openbox.log" 2>&1 &
    WM_PID=$!
    for t in $(seq 100); do
      wm_running && return 0
      kill -0 "$WM_PID" 2>/dev/null || break
      sleep 0.1
    done
    kill -0 "$WM_PID" 2>/dev/null && fail "openbox did not come up in 10 s"
    wait "$WM_PID" 2>/dev/null
    WM_PID=
    note "openbox exited at start (attempt $attempt): $(tr '\n' ' ' <"$WORK/openbox.log")"
    sleep 0.5
  done
  fail "openbox would not start on DISPLAY=$DISPLAY: $(cat "$WORK/openbox.log")"
}

# need_wm: the test checks what a window manager does; fail (or skip) without one.
need_wm() {
  wm_running && return 0
  [ "${SLV_GUI_REQUIRED:-0}" = 1 ] && fail "no window manager runs (SLV_GUI_WM=${SLV_GUI_WM:-openbox})"
  echo "SKIP: no window manager on the display"
  exit 77
}

# Ends the window manager this test started (by its pid).
stop_wm() {
  if [ -n "${WM_PID:-}" ] && kill -0 "$WM_PID" 2>/dev/null; then
    kill "$WM_PID" 2>/dev/null
    wait "$WM_PID" 2>/dev/null
  fi
  WM_PID=
}

# start_viewer ARGS...: slideview in the background, output in $WORK/viewer.log.
start_viewer() {
  "$SLIDEVIEW" "$@" >"$WORK/viewer.log" 2>&1 &
  VIEWER_PID=$!
}

# Ends the viewer this test started (by its pid), if it still runs.
stop_viewer() {
  if [ -n "${VIEWER_PID:-}" ] && kill -0 "$VIEWER_PID" 2>/dev/null; then
    kill "$VIEWER_PID" 2>/dev/null
    wait "$VIEWER_PID" 2>/dev/null
  fi
  VIEWER_PID=
}

# wait_viewer SECONDS: waits for the viewer to exit; sets VIEWER_STATUS (124 on timeout,
# after which the viewer is killed).
wait_viewer() {
  local limit=$1 t=0
  while kill -0 "$VIEWER_PID" 2>/dev/null; do
    if [ "$t" -ge $((limit * 10)) ]; then
      stop_viewer
      VIEWER_STATUS=124
      return
    fi
    sleep 0.1
    t=$((t + 1))
  done
  wait "$VIEWER_PID"
  VIEWER_STATUS=$?
  VIEWER_PID=
}

# wait_window TITLE SECONDS: prints the X id of the viewer's visible window TITLE.
wait_window() {
  local title=$1 limit=$2 t=0 id
  while [ "$t" -lt $((limit * 10)) ]; do
    kill -0 "$VIEWER_PID" 2>/dev/null || fail "the viewer exited before its window '$title' appeared"
    # A GL window is titled "scene.slf (ID)", a Tk one by its own title.
    id=$(xdotool search --all --onlyvisible --pid "$VIEWER_PID" --name "(^$title\$)|( \($title\)\$)" 2>/dev/null | head -1)
    # Tk does not set _NET_WM_PID on its toplevels: a panel is found by its title alone
    # (the GUI tests run one at a time, RUN_SERIAL).
    [ -n "$id" ] || id=$(xdotool search --all --onlyvisible --name "^$title\$" 2>/dev/null | head -1)
    if [ -n "$id" ]; then
      echo "$id"
      return 0
    fi
    sleep 0.1
    t=$((t + 1))
  done
  fail "no visible window '$title' after ${limit}s"
}

# wait_file PATH SECONDS: waits until PATH exists (the drive script's 'ready' signal).
wait_file() {
  local path=$1 limit=$2 t=0
  while [ ! -e "$path" ]; do
    kill -0 "$VIEWER_PID" 2>/dev/null || fail "the viewer exited before writing $(basename "$path")"
    [ "$t" -ge $((limit * 10)) ] && fail "no $(basename "$path") after ${limit}s"
    sleep 0.1
    t=$((t + 1))
  done
}

# pixels_differing A B FUZZ: how many pixels of A and B differ by more than FUZZ
# (ImageMagick notation: 0 = any difference, 10% = more than a tenth of full scale,
# as the colour distance). Alpha is ignored. The images must have the same size.
pixels_differing() {
  local out
  out=$(compare -alpha off -metric AE -fuzz "$3" "$1" "$2" null: 2>&1)
  # compare exits 0 (same), 1 (different) or 2 (error); AE may be printed as 1.2e+04.
  [ $? -le 1 ] || fail "compare $1 $2: $out"
  awk -v v="$out" 'BEGIN { printf "%d\n", v + 0.5 }'
}

image_size() { identify -format '%wx%h' "$1"; }

# cpu_ticks PID: user + system CPU time of PID in clock ticks (/proc/PID/stat, fields
# 14 and 15, counted after the ')' closing the command name).
cpu_ticks() {
  local rest
  rest=$(sed 's/^.*) //' "/proc/$1/stat") || fail "cannot read /proc/$1/stat"
  awk '{ print $12 + $13 }' <<<"$rest"
}
