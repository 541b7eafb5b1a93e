#!/usr/bin/env bash
# Reload: a copy of scenes/panel-mesh.slf in a real window. The user moves the camera
# (a trackball drag) and a panel value (tent(height), set by a --script as a slider
# drag would). Then:
#   - a harmless edit on disk reloads the scene by itself: the same picture as before
#     (camera and panel value kept; were either reset, the picture would change);
#   - an edit that breaks the file keeps the last good scene on screen, the error
#     printed and shown over the picture (the top of the window changes, the rest not);
#   - mending it reloads again and the notice goes; Ctrl+R reloads on demand;
#   - q then quits with 0 (the broken edit's errors went with it).
source "$(dirname "$0")/gui_lib.sh"
gui_init "$@"
need_display

scene="$WORK/tent.slf"
cp "$SRC/scenes/panel-mesh.slf" "$scene" || fail "cannot copy the scene"
echo 'set tent(height) 1.3' >"$WORK/user.tcl"
start_viewer --size 360x280 --script "$WORK/user.tcl" "$scene"
win=$(wait_window wTent 20)
sleep 1.5
xdotool mousemove --window "$win" 120 140 mousedown 1
for x in 140 160 180 200; do xdotool mousemove --window "$win" "$x" 120; sleep 0.05; done
xdotool mouseup 1
sleep 1
import -window "$win" "$WORK/before.png" || fail "cannot capture the window"

reloads() { grep -c '^slideview: reloaded' "$WORK/viewer.log"; }
wait_reloads() {  # N: until the log says N reloads
  local t=0
  until [ "$(reloads)" -ge "$1" ]; do
    kill -0 "$VIEWER_PID" 2>/dev/null || fail "the viewer exited"
    [ "$t" -ge 50 ] && fail "no reload $1 within 5 s"
    sleep 0.1
    t=$((t + 1))
  done
  sleep 1
}

echo '# an edit that changes nothing drawn' >>"$scene"
wait_reloads 1
grep -q 'reloaded .*tent.slf (1 panel value(s) kept)' "$WORK/viewer.log" || fail "the reload did not keep tent(height)"
import -window "$win" "$WORK/after-edit.png"
n=$(pixels_differing "$WORK/before.png" "$WORK/after-edit.png" 10%)
note "after the harmless edit: $n pixels differ"
[ "$n" -lt 200 ] || fail "the picture changed on reload ($n pixels): camera or panel value not kept"

# Broken: a statement cut short.
cp "$scene" "$WORK/good.slf"
echo 'surface sBroken color (1 0' >>"$scene"
t=0
until grep -q 'tent.slf: error: reload: 2 error(s) in the edited file' "$WORK/viewer.log"; do
  [ "$t" -ge 50 ] && fail "the broken edit was not reported within 5 s"
  sleep 0.1
  t=$((t + 1))
done
sleep 1
kill -0 "$VIEWER_PID" 2>/dev/null || fail "the viewer exited on a broken edit"
import -window "$win" "$WORK/broken.png"
crop() { convert "$WORK/$1.png" -crop "$2" +repage "$WORK/$1-$3.png" || fail "cannot crop $1.png"; }
crop broken 360x70+0+0 top; crop after-edit 360x70+0+0 top
crop broken 360x130+0+150 rest; crop after-edit 360x130+0+150 rest
top=$(pixels_differing "$WORK/broken-top.png" "$WORK/after-edit-top.png" 10%)
rest=$(pixels_differing "$WORK/broken-rest.png" "$WORK/after-edit-rest.png" 10%)
note "broken edit: top differs in $top pixels (the notice), the rest in $rest"
[ "$top" -gt 300 ] || fail "no notice over the picture after the broken edit"
[ "$rest" -lt 200 ] || fail "the last good scene did not stay on screen"

cp "$WORK/good.slf" "$scene"
echo '# mended' >>"$scene"
wait_reloads 2
import -window "$win" "$WORK/mended.png"
n=$(pixels_differing "$WORK/before.png" "$WORK/mended.png" 10%)
[ "$n" -lt 200 ] || fail "after mending, the picture is not the scene's ($n pixels differ; notice still up?)"

xdotool mousemove --window "$win" 180 140
xdotool key ctrl+r
wait_reloads 3
xdotool key q
wait_viewer 10
[ "$VIEWER_STATUS" = 0 ] || fail "exit status $VIEWER_STATUS after q"
note "PASS"
