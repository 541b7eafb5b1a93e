#!/usr/bin/env bash
# Exports from a window are of what it shows: after a trackball drag, `slide
# export-scene` writes the camera as turned by the drag (the crystal-ball view), not
# the scene's own camera, which a headless export of the same scene writes.
source "$(dirname "$0")/gui_lib.sh"
gui_init "$@"
need_display

env -u DISPLAY "$SLIDEVIEW" --headless --export-scene "$WORK/still.rib" "$SRC/scenes/demo.slf" >/dev/null 2>&1 ||
  fail "headless export failed"
start_viewer --size 400x300 --eval "after 4000 {slide export-scene $WORK/seen.rib}" "$SRC/scenes/demo.slf"
win=$(wait_window wDemo 20)
sleep 1.5
xdotool mousemove --window "$win" 150 150 mousedown 1
for x in 170 190 210 230 250; do xdotool mousemove --window "$win" "$x" 140; sleep 0.05; done
xdotool mouseup 1
t=0
until [ -s "$WORK/seen.rib" ]; do
  [ "$t" -ge 100 ] && fail "no export from the window within 10 s"
  sleep 0.1
  t=$((t + 1))
done
sleep 0.5
camera() { grep -A1 '^Scale 1 1 -1' "$1" | tail -1; }
note "headless: $(camera "$WORK/still.rib")"
note "window:   $(camera "$WORK/seen.rib")"
[ -n "$(camera "$WORK/seen.rib")" ] || fail "no camera transform in the window's export"
[ "$(camera "$WORK/still.rib")" != "$(camera "$WORK/seen.rib")" ] || fail "the export ignored the trackball drag"
xdotool key --window "$win" q
wait_viewer 10
[ "$VIEWER_STATUS" = 0 ] || fail "exit status $VIEWER_STATUS"
note "PASS"
