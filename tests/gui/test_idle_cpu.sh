#!/usr/bin/env bash
# 1. A static scene open in a window, untouched, uses little CPU: over 2 s of wall time
#    the viewer's user+system time (/proc/PID/stat) must stay below 25% of one core
#    (0.5 s); and its mesh is not re-evaluated meanwhile (idle_watch.tcl).
# 2. A scene whose dynamic values read $SLF_TIME keeps animating on its own
#    (clock_watch.tcl: SLF_TIME, SLF_FRAME and geometry_updates grow).
source "$(dirname "$0")/gui_lib.sh"
gui_init "$@"
need_display

tick=$(getconf CLK_TCK)
start_viewer --size 320x240 --script "$GUI_DIR/idle_watch.tcl" "$GUI_DIR/scenes/static-scene.slf"
wait_file "$WORK/ready" 60
wait_window wStatic 30 >/dev/null
sleep 0.5                                    # let start-up work settle
c0=$(cpu_ticks "$VIEWER_PID")
t0=$(date +%s%N)
sleep 2
c1=$(cpu_ticks "$VIEWER_PID")
t1=$(date +%s%N)
touch "$WORK/stop"
wait_viewer 20
cat "$WORK/viewer.log"
[ "$VIEWER_STATUS" = 0 ] || fail "idle_watch.tcl's check failed (exit $VIEWER_STATUS)"
# percent of one core = ticks / CLK_TCK / wall seconds * 100
pct=$(awk -v c=$((c1 - c0)) -v k="$tick" -v ns=$((t1 - t0)) 'BEGIN { printf "%.1f", 100 * c / k / (ns / 1e9) }')
note "idle static window: $((c1 - c0)) ticks of CPU in $(((t1 - t0) / 1000000)) ms = $pct% of one core (limit 25%)"
awk -v p="$pct" 'BEGIN { exit !(p < 25) }' || fail "an idle window used $pct% of a core"

rm -f "$WORK/ready" "$WORK/stop"
start_viewer --size 200x200 --script "$GUI_DIR/clock_watch.tcl" "$GUI_DIR/scenes/clock-scene.slf"
wait_viewer 60
cat "$WORK/viewer.log"
[ "$VIEWER_STATUS" = 0 ] || fail "the SLF_TIME scene did not keep animating (exit $VIEWER_STATUS)"
note "PASS"
