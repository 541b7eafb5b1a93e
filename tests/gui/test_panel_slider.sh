#!/usr/bin/env bash
# scenes/panel-mesh.slf in a real window with its real Tk panel: drive_panel.tcl drags
# the sliders with `event generate` and checks slide stats / the evaluated mesh; here
# we check the viewer's exit status and that the screenshots changed with the sliders.
source "$(dirname "$0")/gui_lib.sh"
gui_init "$@"
need_display

start_viewer --size 400x300 --script "$GUI_DIR/drive_panel.tcl" "$SRC/scenes/panel-mesh.slf"
wait_viewer 90
cat "$WORK/viewer.log"
[ "$VIEWER_STATUS" = 0 ] || fail "the drive script's checks failed (exit $VIEWER_STATUS)"

for f in before after-height after-twist; do
  [ -f "$WORK/$f.png" ] || fail "no $f.png from slide screenshot"
  [ "$(image_size "$WORK/$f.png")" = 400x300 ] || fail "$f.png is $(image_size "$WORK/$f.png"), not the window's 400x300"
done
# Thresholds: the peak moves by 0.65 and the rim by up to 0.4 units in a 400x300 view,
# which repaints thousands of pixels; 1% (1200 pixels) differing by more than 10%
# is far above rendering noise (identical frames give 0).
for pair in "before after-height" "after-height after-twist"; do
  set -- $pair
  n=$(pixels_differing "$WORK/$1.png" "$WORK/$2.png" 10%)
  note "$1.png vs $2.png: $n pixels differ by more than 10%"
  [ "$n" -gt 1200 ] || fail "$2.png hardly differs from $1.png ($n pixels): the picture did not follow the slider"
done
note "PASS"
