#!/usr/bin/env bash
# A corpus-style scene (source SLIDEUI.tcl with no such file beside it, the legacy
# 10-argument CreateScale, {expr $name_field} values) in a real window with real Tk:
# its slider, dragged with `event generate`, moves the geometry and the picture.
source "$(dirname "$0")/gui_lib.sh"
gui_init "$@"
need_display

[ -e "$GUI_DIR/legacy/SLIDEUI.tcl" ] && fail "legacy/ must not have its own SLIDEUI.tcl"
start_viewer --size 320x240 --script "$GUI_DIR/drive_legacy.tcl" "$GUI_DIR/legacy/legacy-pyramid.slf"
wait_viewer 90
cat "$WORK/viewer.log"
[ "$VIEWER_STATUS" = 0 ] || fail "the drive script's checks failed (exit $VIEWER_STATUS)"
grep -q "error" "$WORK/viewer.log" && fail "the viewer reported errors"
# The apex rises from 0.5 to 1.7 in a 320x240 view: 1% of the pixels (768) changing
# by more than 10% is far above noise.
n=$(pixels_differing "$WORK/before.png" "$WORK/after.png" 10%)
note "before.png vs after.png: $n pixels differ by more than 10%"
[ "$n" -gt 768 ] || fail "the picture did not follow the slider ($n pixels changed)"
note "PASS"
