#!/usr/bin/env bash
# The same static scene at 320x240 three ways: offscreen (--headless -o, OSMesa),
# `slide screenshot` in a real window (the window's framebuffer), and the window's
# pixels as the X server has them (ImageMagick `import -window`). All three must
# agree within a tolerance; then `q` in the window quits with status 0.
source "$(dirname "$0")/gui_lib.sh"
gui_init "$@"
need_display

scene="$GUI_DIR/scenes/static-scene.slf"
"$SLIDEVIEW" --headless --size 320x240 -o "$WORK/headless.png" "$scene" >"$WORK/headless.log" 2>&1 ||
  { cat "$WORK/headless.log"; fail "headless render failed"; }

start_viewer --size 320x240 --script "$GUI_DIR/shot_ready.tcl" "$scene"
wait_file "$WORK/ready" 60
win=$(wait_window wStatic 30)
title=$(xdotool getwindowname "$win")
[ "$title" = "static-scene.slf (wStatic)" ] || fail "the GL window is titled '$title', not 'static-scene.slf (wStatic)'"
import -window "$win" "$WORK/window.png" || fail "import -window $win failed"

# q in the window quits cleanly. xdotool sends a real key press (XTEST) to the window
# under the pointer, as a user would.
xdotool mousemove --window "$win" 20 20 key q
wait_viewer 20
[ "$VIEWER_STATUS" = 0 ] || fail "q should quit with status 0, got $VIEWER_STATUS"

for f in headless framebuffer window; do
  [ "$(image_size "$WORK/$f.png")" = 320x240 ] || fail "$f.png is $(image_size "$WORK/$f.png"), not 320x240"
done
# The framebuffer read back and the X window are the same pixels: at most 0.5% (384
# pixels) may differ at all (nothing is expected to).
n=$(pixels_differing "$WORK/framebuffer.png" "$WORK/window.png" 0)
note "framebuffer.png vs window.png: $n pixels differ"
[ "$n" -le 384 ] || fail "the window on screen differs from slide screenshot in $n pixels"

# Window vs headless: both are Mesa llvmpipe, but the window's GLX visual and the
# OSMesa buffer may resolve multisampled edges differently. Tolerance: at most 2%
# of the pixels (1536) may differ by more than 10% (colour distance), i.e. only
# anti-aliased edge pixels; the shapes, colours and shading must be the same.
for f in framebuffer window; do
  n=$(pixels_differing "$WORK/headless.png" "$WORK/$f.png" 10%)
  note "headless.png vs $f.png: $n pixels differ by more than 10%"
  [ "$n" -le 1536 ] || fail "$f.png differs from the headless render in $n pixels (> 1536)"
done
# The picture is not trivially empty: the tetrahedron's lit facets, the floor (one
# colour: a flat face under a directional light and the infinite viewer) and their
# anti-aliased edges give a few dozen colours (31 today); an empty or black frame one
# or two.
k=$(identify -format '%k' "$WORK/headless.png")
note "headless.png has $k distinct colours"
[ "$k" -ge 20 ] || fail "headless.png looks empty ($k colours)"
note "PASS"
