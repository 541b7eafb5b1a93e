#!/usr/bin/env bash
# 1. A static scene open in a window, untouched, uses little CPU: over 2 s of wall time
#    the viewer's user+system time (/proc/PID/stat) must stay below 25% of one core
#    (0.5 s); and its mesh is not re-evaluated meanwhile (idle_watch.tcl).
#    The same limit for scenes/panel-mesh.slf untouched: a real Tk panel and about
#    400 dynamic values (re-evaluated by every loop iteration; their values do not
#    change, so nothing is rebuilt or redrawn).
# 2. A scene whose dynamic values read $SLF_TIME keeps animating on its own
#    (clock_watch.tcl: SLF_TIME, SLF_FRAME and geometry_updates grow).
source "$(dirname "$0")/gui_lib.sh"
gui_init "$@"
need_display

tick=$(getconf CLK_TCK)
# measure_idle LABEL: CPU of the running viewer over 2 s of wall time, checked < 25%.
measure_idle() {
  local c0 c1 t0 t1 pct
  sleep 0.5                                  # let start-up work settle
  c0=$(cpu_ticks "$VIEWER_PID")
  t0=$(date +%s%N)
  sleep 2
  c1=$(cpu_ticks "$VIEWER_PID")
  t1=$(date +%s%N)
  # percent of one core = ticks / CLK_TCK / wall seconds * 100
  pct=$(awk -v c=$((c1 - c0)) -v k="$tick" -v ns=$((t1 - t0)) 'BEGIN { printf "%.1f", 100 * c / k / (ns / 1e9) }')
  note "$1: $((c1 - c0)) ticks of CPU in $(((t1 - t0) / 1000000)) ms = $pct% of one core (limit 25%)"
  awk -v p="$pct" 'BEGIN { exit !(p < 25) }' || fail "$1 used $pct% of a core"
}

start_viewer --size 320x240 --script "$GUI_DIR/idle_watch.tcl" "$GUI_DIR/scenes/static-scene.slf"
wait_file "$WORK/ready" 60
wait_window wStatic 30 >/dev/null
measure_idle "idle static window"
touch "$WORK/stop"
wait_viewer 20
cat "$WORK/viewer.log"
[ "$VIEWER_STATUS" = 0 ] || fail "idle_watch.tcl's check failed (exit $VIEWER_STATUS)"

start_viewer --size 400x300 "$SRC/scenes/panel-mesh.slf"
win=$(wait_window wTent 60)
measure_idle "idle panel-mesh.slf with its Tk panel"
xdotool mousemove --window "$win" 20 20 key Escape
wait_viewer 20
[ "$VIEWER_STATUS" = 0 ] || fail "Esc should quit panel-mesh.slf with status 0, got $VIEWER_STATUS"

rm -f "$WORK/ready" "$WORK/stop"
start_viewer --size 200x200 --script "$GUI_DIR/clock_watch.tcl" "$GUI_DIR/scenes/clock-scene.slf"
wait_viewer 60
cat "$WORK/viewer.log"
[ "$VIEWER_STATUS" = 0 ] || fail "the SLF_TIME scene did not keep animating (exit $VIEWER_STATUS)"
note "PASS"
