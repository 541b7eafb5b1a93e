#!/usr/bin/env bash
# The viewer's keyboard and mouse controls (slideview --help), driven with real X
# input (xdotool, XTEST) in a static scene, seen through `import -window`:
#   w toggles the wireframe overlay (picture changes; a second w restores it exactly),
#   F1 shows and hides the ImGui overlay the same way,
#   s writes slideview-1.png (the window's picture) into the folder slideview was
#     started in (not the scene's folder, where it runs) and prints its absolute path;
#     a second s does not overwrite an earlier session's slideview-2.png there,
#   a left drag rotates (trackball), Home resets the view exactly, the wheel zooms,
#   f fits the scene again after a zoom and a pan pushed it off the window,
#   Esc quits with status 1 (the scene has one error: the cycle added below).
source "$(dirname "$0")/gui_lib.sh"
gui_init "$@"
need_display

# The scene is copied into the work folder and the viewer started from $WORK/started,
# so that `s` must write there and not beside the scene. A group that
# instances itself twice is added under a root the render does not draw: the overlay's
# scene tree (F1) lists it once, cut (it used to expand it 2^32 times: a hang).
cp "$GUI_DIR/scenes/static-scene.slf" "$WORK/scene.slf"
cat >> "$WORK/scene.slf" <<'EOF'
group gLoop instance gLoop endinstance instance gLoop endinstance endgroup
group gLoopRoot instance gLoop endinstance endgroup
EOF
mkdir -p "$WORK/started" || fail "cannot make $WORK/started"
echo "an earlier session's screenshot" >"$WORK/started/slideview-2.png"
cd "$WORK/started" || fail "cannot cd to $WORK/started"
start_viewer --size 320x240 --script "$GUI_DIR/shot_ready.tcl" "$WORK/scene.slf"
cd "$GUI_DIR" || fail "cannot cd back to $GUI_DIR"
wait_file "$WORK/ready" 60
win=$(wait_window wStatic 30)
xdotool mousemove --window "$win" 160 120

shot() { import -window "$win" "$WORK/$1.png" || fail "import -window $win failed"; }
# until_differs NAME REF: captures NAME until it differs from REF in more than 200
# pixels (by more than 10%), for at most 10 s: the redraw after input is asynchronous.
until_differs() {
  local i n
  for i in $(seq 50); do
    shot "$1"
    n=$(pixels_differing "$WORK/$1.png" "$WORK/$2.png" 10%)
    [ "$n" -gt 200 ] && { note "$1 vs $2: $n pixels changed"; return 0; }
    sleep 0.2
  done
  fail "$1: the picture did not change after the input ($n pixels)"
}
# until_same NAME REF: captures NAME until it equals REF exactly, for at most 10 s.
until_same() {
  local i n
  for i in $(seq 50); do
    shot "$1"
    n=$(pixels_differing "$WORK/$1.png" "$WORK/$2.png" 0)
    [ "$n" = 0 ] && { note "$1 is identical to $2"; return 0; }
    sleep 0.2
  done
  fail "$1: the picture did not return to $2 ($n pixels differ)"
}

shot start
xdotool key w
until_differs wire start
xdotool key w
until_same unwire start

# F1 shows the Dear ImGui overlay (panels over the picture); F1 again hides it.
xdotool key F1
until_differs overlay start
xdotool key F1
until_same nooverlay start

xdotool key s
shot1="$WORK/started/slideview-1.png"
for i in $(seq 50); do [ -f "$shot1" ] && break; sleep 0.2; done
[ -f "$shot1" ] || fail "s wrote no slideview-1.png in the folder slideview was started in"
[ -f "$WORK/slideview-1.png" ] && fail "s wrote slideview-1.png beside the scene, not where slideview was started"
# The message may follow the file by a moment (the log is the viewer's stderr).
for i in $(seq 50); do grep -qF "wrote $shot1" "$WORK/viewer.log" && break; sleep 0.1; done
grep -qF "wrote $shot1" "$WORK/viewer.log" || fail "s did not name the absolute file it wrote ($shot1)"
n=$(pixels_differing "$shot1" "$WORK/start.png" 0)
[ "$n" -le 384 ] || fail "slideview-1.png differs from the window in $n pixels"
# A second s skips the number an earlier session used.
xdotool key s
for i in $(seq 50); do grep -qF "wrote $WORK/started/slideview-3.png" "$WORK/viewer.log" && break; sleep 0.1; done
grep -qF "wrote $WORK/started/slideview-3.png" "$WORK/viewer.log" || fail "the second s did not write slideview-3.png"
[ "$(cat "$WORK/started/slideview-2.png")" = "an earlier session's screenshot" ] || fail "s overwrote slideview-2.png"

# Trackball: press, move in steps, release.
xdotool mousemove --window "$win" 120 120 mousedown 1
for x in 140 160 180 200; do xdotool mousemove --window "$win" "$x" 110; sleep 0.05; done
xdotool mouseup 1
until_differs rotated start
xdotool key Home
until_same reset start

xdotool mousemove --window "$win" 160 120 click 4 click 4 click 4
until_differs zoomed start
xdotool key Home
until_same reset2 start

# f fits the whole scene after a pan and a zoom that push it out of the window: the
# drawn part (trimmed off the background) comes back whole, off the edges, and large.
xdotool mousemove --window "$win" 160 120 click 4 click 4 click 4 click 4 click 4 click 4 click 4 click 4
xdotool mousemove --window "$win" 100 100 mousedown 3
for x in 140 180 220 260; do xdotool mousemove --window "$win" "$x" 160; sleep 0.05; done
xdotool mouseup 3
until_differs pushed start
xdotool key f
until_differs fitted pushed
read -r fw fh fx fy <<<"$(convert "$WORK/fitted.png" -fuzz 8% -trim -format '%w %h %X %Y' info: | tr -d '+')"
note "fitted: the drawing is ${fw}x${fh} at $fx,$fy"
[ "$fx" -gt 0 ] && [ "$fy" -gt 0 ] && [ $((fx + fw)) -lt 320 ] && [ $((fy + fh)) -lt 240 ] ||
  fail "after f the scene still touches the window's edges (${fw}x${fh} at $fx,$fy)"
[ "$fw" -ge 120 ] || [ "$fh" -ge 120 ] || fail "after f the scene is small (${fw}x${fh})"
xdotool key Home
until_same reset3 start

xdotool key Escape
wait_viewer 20
[ "$VIEWER_STATUS" = 1 ] || fail "Esc should quit with status 1 (the scene reports its cycle), got $VIEWER_STATUS"
grep -q "group gLoop: instances itself" "$WORK/viewer.log" || fail "the cycle was not reported"
note "PASS"
