#!/usr/bin/env bash
# A long evaluation in a real window: scenes/terrain-random.slf with 25000 points and
# the quadratic SLF_TERRAIN_DELAUNAY_INCREMENTAL_SLOW (tens of seconds). While it runs
# the GL window's title shows how far it is (and its picture the progress panel), -v
# prints it, the Tk panel still takes clicks (a binding writes a file when one
# arrives), and Esc cancels it: the viewer says so, stays up with the previous (empty)
# result, and quits normally afterwards. A broken program fails one of these: no
# progress in the title (nothing pumps events), no click file (Tk frozen), no cancel
# message or the viewer gone after Esc (Esc quit instead, or the cancel crashed).
source "$(dirname "$0")/gui_lib.sh"
gui_init "$@"
need_display

# SLV_GUI_OUT is exported by gui_init; the binding runs in the scene's interpreter.
start_viewer -v --size 400x300 --define iPoints=25000 --set 'oTerrain(type)=1' \
  --eval 'bind all <ButtonPress-1> {+ set f [open $::env(SLV_GUI_OUT)/clicked w]; puts $f %W; close $f}' \
  "$SRC/scenes/terrain-random.slf"

# The title carries the progress once the evaluation has run a quarter second.
t=0 win=
while [ -z "$win" ]; do
  kill -0 "$VIEWER_PID" 2>/dev/null || fail "the viewer exited during the evaluation"
  [ "$t" -ge 300 ] && fail "no window titled with the evaluation's progress after 30 s"
  win=$(xdotool search --all --onlyvisible --pid "$VIEWER_PID" --name 'terrain oTerrain [0-9]+% \(Esc cancels\)' 2>/dev/null | head -1)
  sleep 0.1
  t=$((t + 1))
done
# WM_NAME (what xdotool getwindowname reads) is set once by GLFW; the title as window
# managers show it is _NET_WM_NAME.
title_of() { xprop -id "$1" _NET_WM_NAME | sed 's/^[^"]*"//; s/"$//'; }
note "progress in the title: $(title_of "$win")"
sleep 1
import -window "$win" "$WORK/progress.png" || fail "cannot capture the GL window"

# The Tk panel answers a click while the evaluation runs.
panel=$(xdotool search --all --onlyvisible --classname '^ui$' 2>/dev/null | head -1)
[ -n "$panel" ] || fail "no Tk panel window"
xdotool mousemove --window "$panel" 30 30 click 1  # over the panel's first radio group
wait_file "$WORK/clicked" 5
note "the panel took a click during the evaluation: $(cat "$WORK/clicked")"
grep -q 'terrain oTerrain: Delaunay: inserting points' "$WORK/viewer.log" || fail "-v printed no progress line"
grep -q 'INCREMENTAL_SLOW tests every triangle' "$WORK/viewer.log" || fail "no warning before the quadratic stage"

# Esc in the GL window cancels; the viewer stays.
xdotool mousemove --window "$win" 200 150
xdotool key --window "$win" Escape 2>/dev/null || xdotool key Escape
t=0
until grep -q 'evaluation cancelled in Delaunay' "$WORK/viewer.log"; do
  [ "$t" -ge 100 ] && fail "Esc did not cancel the evaluation within 10 s"
  kill -0 "$VIEWER_PID" 2>/dev/null || fail "the viewer exited on Esc instead of cancelling"
  sleep 0.1
  t=$((t + 1))
done
sleep 1
kill -0 "$VIEWER_PID" 2>/dev/null || fail "the viewer exited after the cancel"
title=$(title_of "$win")
note "after Esc: '$title'"
case "$title" in *"Esc cancels"*) fail "the title still shows progress after the cancel" ;; esac
grep 'evaluation cancelled' "$WORK/viewer.log"

# Still live: q quits normally.
xdotool mousemove --window "$win" 200 150
xdotool key --window "$win" q 2>/dev/null || xdotool key q
wait_viewer 10
[ "$VIEWER_STATUS" = 0 ] || fail "exit status $VIEWER_STATUS after q"
note "PASS"
