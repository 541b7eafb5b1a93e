#!/usr/bin/env bash
# A scale's -command runs once as its panel comes up (SLIDE's Tk 8.2-8.4; docs/
# tcl-libraries.md, "Scales at start-up"), headless with the Tk stand-ins and in a
# window with real Tk: scenes/scale-startup.slf builds a 3-spiked star in tclinit and
# its scale (5) rebuilds it with 5. The headless picture must be the 5-spiked one and
# the window's must match it.
source "$(dirname "$0")/gui_lib.sh"
gui_init "$@"
need_display

scene="$GUI_DIR/scenes/scale-startup.slf"
headless() {  # headless NAME ARGS...: a 320x240 render without X (the stand-ins)
  local name=$1
  shift
  env -u DISPLAY "$SLIDEVIEW" --headless --size 320x240 -o "$WORK/$name.png" "$@" "$scene" \
    >"$WORK/$name.log" 2>&1 || { cat "$WORK/$name.log"; fail "headless render $name failed"; }
}

out=$(env -u DISPLAY "$SLIDEVIEW" --check --eval 'puts "calls=$calls built=$built"' "$scene" 2>&1)
note "headless start-up: $out"
[ "$out" = "calls=3 5 built=5" ] || fail "headless: expected 'calls=3 5 built=5' (tclinit's 3, then the scale's 5), got '$out'"

headless headless
# References: the star rebuilt by hand (--eval runs after start-up, before the first
# frame) with 5 spikes must be the same picture; with 3, a clearly different one.
headless five --eval 'BuildStar 5'
headless three --eval 'BuildStar 3'
n=$(pixels_differing "$WORK/headless.png" "$WORK/five.png" 0)
note "headless.png vs five.png: $n pixels differ"
[ "$n" = 0 ] || fail "the headless start-up picture is not the 5-spiked star ($n pixels differ)"
n=$(pixels_differing "$WORK/headless.png" "$WORK/three.png" 10%)
note "headless.png vs three.png: $n pixels differ by more than 10%"
# Two spikes more repaint thousands of pixels at this size (1% = 768 is far above noise).
[ "$n" -gt 768 ] || fail "3 and 5 spikes hardly differ ($n pixels): the test cannot tell them apart"

start_viewer --size 320x240 --script "$GUI_DIR/scale_startup_ready.tcl" "$scene"
wait_file "$WORK/ready" 60
win=$(wait_window wStar 30)
import -window "$win" "$WORK/window.png" || fail "import -window $win failed"
xdotool mousemove --window "$win" 20 20 key q
wait_viewer 20
[ "$VIEWER_STATUS" = 0 ] || fail "the viewer's checks failed or q did not quit (status $VIEWER_STATUS)"
grep -q "^FAIL" "$WORK/viewer.log" && fail "the drive script reported a failure"

# Window vs headless, with test_window_vs_headless.sh's tolerance: at most 2% of the
# pixels (1536) may differ by more than 10% (anti-aliased edges only).
for f in framebuffer window; do
  [ "$(image_size "$WORK/$f.png")" = 320x240 ] || fail "$f.png is $(image_size "$WORK/$f.png"), not 320x240"
  n=$(pixels_differing "$WORK/headless.png" "$WORK/$f.png" 10%)
  note "headless.png vs $f.png: $n pixels differ by more than 10%"
  [ "$n" -le 1536 ] || fail "$f.png differs from the headless render in $n pixels (> 1536)"
done
note "PASS"
