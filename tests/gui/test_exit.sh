#!/usr/bin/env bash
# `exit N` from Tcl ends the windowed viewer cleanly with status N: from a --script
# (3) and from a Tk button callback during the main loop (4). A clean end is: the
# given status, within a few seconds, and no Tcl error reported.
source "$(dirname "$0")/gui_lib.sh"
gui_init "$@"
need_display

scene="$SRC/scenes/tetrahedron.slf"
start_viewer --size 200x150 --script "$GUI_DIR/exit_from_script.tcl" "$scene"
wait_viewer 60
cat "$WORK/viewer.log"
[ "$VIEWER_STATUS" = 3 ] || fail "exit 3 from a --script: status $VIEWER_STATUS"
[ -s "$WORK/viewer.log" ] && fail "exit 3 should end silently"

start_viewer --size 200x150 --script "$GUI_DIR/exit_from_button.tcl" "$scene"
wait_viewer 60
cat "$WORK/viewer.log"
[ "$VIEWER_STATUS" = 4 ] || fail "exit 4 from a Tk button: status $VIEWER_STATUS"
[ -s "$WORK/viewer.log" ] && fail "exit 4 from a button should end silently"
note "PASS"
