#!/usr/bin/env bash
# Window placement under a real window manager (openbox, started by gui_lib.sh): for
# scenes/demo.slf, scenes/terrain-random.slf and a panel taller than the screen
# (scenes/tall-panel.slf), every window of the viewer (GL window and Tk panels) is
# shown whole on the screen, with its frame, and no two frames overlap. Read from the X
# server (xwininfo, _NET_FRAME_EXTENTS), not from the viewer's own report. A panel the
# scene leaves untitled is titled with the scene's file name. scripts/test
# runs this on a 1366x768 screen, the smallest slideview lays out for.
source "$(dirname "$0")/gui_lib.sh"
gui_init "$@"
need_display
need_wm

read -r SW SH <<<"$(xdotool getdisplaygeometry)"
note "screen ${SW}x${SH}"

# frame_rect ID -> "X Y W H" of the window with its decorations, in root coordinates.
frame_rect() {
  local info x y w h ext l=0 r=0 t=0 b=0
  # (xwininfo -id "" would wait for a click on a window.)
  [ -n "$1" ] || fail "frame_rect: no window id"
  info=$(xwininfo -id "$1") || fail "xwininfo -id $1"
  x=$(awk '/Absolute upper-left X/ { print $NF }' <<<"$info")
  y=$(awk '/Absolute upper-left Y/ { print $NF }' <<<"$info")
  w=$(awk '/^ *Width:/ { print $NF }' <<<"$info")
  h=$(awk '/^ *Height:/ { print $NF }' <<<"$info")
  grep -q "Map State: IsViewable" <<<"$info" || fail "window $1 is not viewable"
  # _NET_FRAME_EXTENTS(CARDINAL) = left, right, top, bottom
  ext=$(xprop -id "$1" _NET_FRAME_EXTENTS 2>/dev/null | grep -o '[0-9]*, [0-9]*, [0-9]*, [0-9]*' || true)
  [ -n "$ext" ] && IFS=', ' read -r l r t b <<<"$ext"
  echo "$((x - l)) $((y - t)) $((w + l + r)) $((h + t + b))"
}

# check_scene SCENE GL_TITLE PANEL_TITLE...: starts the viewer, waits for its windows
# and for the placement to settle, and checks the rectangles.
check_scene() {
  local scene=$1 gl=$2
  shift 2
  start_viewer -v "$scene"
  local ids=() names=() id t
  # (wait_window's fail ends only the $( ) subshell: an empty id is the failure here.)
  id=$(wait_window "$gl" 60) || exit 1
  ids+=("$id")
  names+=("GL $gl")
  for t in "$@"; do
    id=$(wait_window "$t" 30) || exit 1
    ids+=("$id")
    names+=("panel '$t'")
  done
  # The viewer places the windows once they are shown; wait for the report, then for
  # the window manager to carry the moves out (two equal readings).
  for t in $(seq 100); do grep -q "slideview: panel" "$WORK/viewer.log" && break; sleep 0.1; done
  # (Only a wait: what counts is what the X server shows, checked below.)
  grep -q "slideview: panel" "$WORK/viewer.log" || note "$(basename "$scene"): the viewer reported no placement"
  local prev= now=
  for t in $(seq 30); do
    now=$(for id in "${ids[@]}"; do frame_rect "$id" || exit 1; done) || exit 1
    [ "$now" = "$prev" ] && break
    prev=$now
    sleep 0.3
  done
  local rects=()
  mapfile -t rects <<<"$now"
  local i j
  for i in "${!rects[@]}"; do
    read -r x y w h <<<"${rects[$i]}"
    note "$(basename "$scene"): ${names[$i]}: frame ${w}x${h} at $x,$y"
    [ "$x" -ge 0 ] && [ "$y" -ge 0 ] && [ $((x + w)) -le "$SW" ] && [ $((y + h)) -le "$SH" ] ||
      fail "$(basename "$scene"): ${names[$i]} (${w}x${h} at $x,$y) is not inside the ${SW}x${SH} screen"
    for j in "${!rects[@]}"; do
      [ "$j" -gt "$i" ] || continue
      read -r x2 y2 w2 h2 <<<"${rects[$j]}"
      if [ "$x" -lt $((x2 + w2)) ] && [ "$x2" -lt $((x + w)) ] && [ "$y" -lt $((y2 + h2)) ] && [ "$y2" -lt $((y + h)) ]; then
        fail "$(basename "$scene"): ${names[$i]} (${rects[$i]}) overlaps ${names[$j]} (${rects[$j]})"
      fi
    done
  done
  import -window root "$WORK/$(basename "$scene" .slf).png" 2>/dev/null
  stop_viewer
}

check_scene "$SRC/scenes/demo.slf" wDemo "demo: subdivision"
# Its panel has no title of its own: the viewer gives it the scene's name.
check_scene "$SRC/scenes/terrain-random.slf" slideview "terrain-random.slf: ui"
check_scene "$GUI_DIR/scenes/tall-panel.slf" wTall "tall panel"
grep -q "panel .slfWindow.tall at .*, scrolling" "$WORK/viewer.log" ||
  fail "the tall panel was not made to scroll"
note "PASS"
