#!/usr/bin/env bash
# `exit N` from Tcl ends the windowed viewer cleanly with status N: from a --script
# (3) and from a Tk button callback during the main loop (4). A clean end is: the
# given status, within a few seconds, and no Tcl error reported.
# Closing windows as a window manager would (WM_DELETE_WINDOW, close_window.py):
# closing one of two GL windows keeps the viewer running, closing the last one quits
# with status 0, Tk panels notwithstanding.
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
start_viewer --size 160x120 "$GUI_DIR/scenes/two-windows.slf"
left=$(wait_window wLeft 60)
right=$(wait_window wRight 30)
python3 "$GUI_DIR/close_window.py" "$left" || fail "close_window.py failed"
sleep 1
kill -0 "$VIEWER_PID" 2>/dev/null || fail "closing one of two windows ended the viewer"
python3 "$GUI_DIR/close_window.py" "$right" || fail "close_window.py failed"
wait_viewer 20
[ "$VIEWER_STATUS" = 0 ] || fail "closing the last window: status $VIEWER_STATUS, expected 0"

start_viewer --size 200x150 "$SRC/scenes/panel-mesh.slf"
win=$(wait_window wTent 60)
python3 "$GUI_DIR/close_window.py" "$win" || fail "close_window.py failed"
wait_viewer 20
[ "$VIEWER_STATUS" = 0 ] || fail "closing panel-mesh.slf's only GL window: status $VIEWER_STATUS, expected 0"
note "PASS"
