#!/usr/bin/env bash
# `f` fits the scene after a pan and a zoom, in scenes/demo.slf under openbox, with
# real X input: a shift+left drag pans, the wheel zooms in until the scene overflows
# the window, then f. The drawing (everything not the background colour) must then lie
# inside the window, off its edges, be large, and be centred (the pan undone).
source "$(dirname "$0")/gui_lib.sh"
gui_init "$@"
need_display

start_viewer -v "$SRC/scenes/demo.slf"
win=$(wait_window wDemo 60) || exit 1
for t in $(seq 100); do grep -q "slideview: panel" "$WORK/viewer.log" && break; sleep 0.1; done
sleep 1
read -r W H <<<"$(xwininfo -id "$win" | awk '/^ *Width:/ { w = $NF } /^ *Height:/ { h = $NF } END { print w, h }')"
note "GL window ${W}x${H}"
shot() { import -window "$win" "$WORK/$1.png" || fail "import -window $win failed"; }
# drawing NAME -> "w h x y" of the drawing: the shot trimmed of the background.
drawing() { convert "$WORK/$1.png" -fuzz 8% -trim -format '%w %h %X %Y' info: | tr -d '+'; }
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

shot start
cx=$((W / 2)); cy=$((H / 2))
xdotool mousemove --window "$win" "$cx" "$cy"
for i in $(seq 10); do xdotool click 4; done
until_differs zoomed start
# Pan: shift + left drag towards the lower right.
xdotool mousemove --window "$win" "$cx" "$cy" keydown shift mousedown 1
for d in 30 60 90 120; do xdotool mousemove --window "$win" $((cx + d)) $((cy + d / 2)); sleep 0.05; done
xdotool mouseup 1 keyup shift
until_differs pushed zoomed
read -r pw ph px py <<<"$(drawing pushed)"
note "before f: the drawing is ${pw}x${ph} at $px,$py"
# The zoom and pan must have pushed the scene against the window's edges, or f has
# nothing to fit.
[ "$px" -le 0 ] || [ "$py" -le 0 ] || [ $((px + pw)) -ge "$W" ] || [ $((py + ph)) -ge "$H" ] ||
  fail "the zoom and pan did not push the scene off the window (${pw}x${ph} at $px,$py)"

xdotool key f
until_differs fitted pushed
read -r fw fh fx fy <<<"$(drawing fitted)"
note "after f: the drawing is ${fw}x${fh} at $fx,$fy"
[ "$fx" -gt 0 ] && [ "$fy" -gt 0 ] && [ $((fx + fw)) -lt "$W" ] && [ $((fy + fh)) -lt "$H" ] ||
  fail "after f the scene still touches the window's edges (${fw}x${fh} at $fx,$fy)"
[ $((fw * 2)) -ge "$W" ] || [ $((fh * 2)) -ge "$H" ] || fail "after f the scene is small (${fw}x${fh} in ${W}x${H})"
# The drawing's centre within a tenth of the window's size of the window's centre.
dx=$((fx + fw / 2 - W / 2)); dy=$((fy + fh / 2 - H / 2))
[ "${dx#-}" -le $((W / 10)) ] && [ "${dy#-}" -le $((H / 10)) ] ||
  fail "after f the scene is off-centre by $dx,$dy"
note "PASS"
