#!/usr/bin/env bash
# Redraw on expose, with no input: a window mapped over the GL window and taken away
# again (an xlogo), and the scene's own panel moved over it and back, must not leave
# their ghost in the GL window. The viewer idles (a static scene waits for events);
# only the expose events (GLFW's refresh callback, window_loop.cpp) can make it redraw.
# Seen from the X server: `import -window root` cropped to the GL window's area.
source "$(dirname "$0")/gui_lib.sh"
gui_init "$@"
need_display
need_wm
command -v xlogo >/dev/null 2>&1 || fail "xlogo is not installed (x11-apps)"

start_viewer -v "$SRC/scenes/demo.slf"
gl=$(wait_window wDemo 60) || exit 1
panel=$(wait_window "demo: subdivision" 30) || exit 1
for t in $(seq 100); do grep -q "slideview: panel" "$WORK/viewer.log" && break; sleep 0.1; done
sleep 1  # the placement carried out, the first frames drawn

# The GL window's client area in root coordinates.
info=$(xwininfo -id "$gl")
X=$(awk '/Absolute upper-left X/ { print $NF }' <<<"$info")
Y=$(awk '/Absolute upper-left Y/ { print $NF }' <<<"$info")
W=$(awk '/^ *Width:/ { print $NF }' <<<"$info")
H=$(awk '/^ *Height:/ { print $NF }' <<<"$info")
note "GL window ${W}x${H} at $X,$Y"
region() { import -window root -crop "${W}x${H}+${X}+${Y}" +repage "$WORK/$1.png" || fail "import failed"; }
region before

# until_back NAME: the region equals `before` again (antialiasing aside: at most 20
# pixels off by more than 2%) within 5 s, or the ghost stayed.
until_back() {
  local i n
  for i in $(seq 25); do
    region "$1"
    n=$(pixels_differing "$WORK/$1.png" "$WORK/before.png" 2%)
    [ "$n" -le 20 ] && { note "$1: the scene is back ($n pixels differ)"; return 0; }
    sleep 0.2
  done
  fail "$1: the GL window still shows the covering window after it went ($n pixels differ from before)"
}

# 1. Another client's window over the middle of the GL window, then gone.
xlogo -geometry "$((W / 2))x$((H / 2))+$((X + W / 4))+$((Y + H / 4))" &
logo=$!
for t in $(seq 50); do xdotool search --onlyvisible --pid "$logo" >/dev/null 2>&1 && break; sleep 0.1; done
sleep 0.5
region covered
n=$(pixels_differing "$WORK/covered.png" "$WORK/before.png" 2%)
note "covered by xlogo: $n pixels differ"
[ "$n" -gt 2000 ] || { kill "$logo"; fail "xlogo did not cover the GL window ($n pixels); the test proves nothing"; }
kill "$logo"; wait "$logo" 2>/dev/null
until_back after-xlogo

# 2. The panel moved over the GL window by the window manager, then back.
read -r px py <<<"$(xwininfo -id "$panel" | awk '/Absolute upper-left X/ { x = $NF } /Absolute upper-left Y/ { y = $NF } END { print x, y }')"
# (The viewer gave the GL window the focus, so it is on top: raise the panel first.)
xdotool windowactivate --sync "$panel" 2>/dev/null || xdotool windowraise "$panel"
xdotool windowmove "$panel" "$((X + 20))" "$((Y + 20))"
sleep 0.8
region panel-over
n=$(pixels_differing "$WORK/panel-over.png" "$WORK/before.png" 2%)
note "panel over the GL window: $n pixels differ"
[ "$n" -gt 2000 ] || fail "the panel did not move over the GL window ($n pixels)"
xdotool windowmove "$panel" "$px" "$py"
until_back after-panel
note "PASS"
