#!/usr/bin/env bash
# Relative output paths of a script's `slide screenshot FILE` go to the folder slideview
# was started in, not the scene's folder (where the scene runs), and the command returns
# the absolute file it wrote. (The `s` key is checked in tests/gui/test_keys_mouse.sh.)
set -uo pipefail
SLIDEVIEW=${1:?usage: test_screenshot_paths.sh SLIDEVIEW WORK}
SLIDEVIEW=$(cd "$(dirname "$SLIDEVIEW")" && pwd)/$(basename "$SLIDEVIEW")
WORK=${2:?usage: test_screenshot_paths.sh SLIDEVIEW WORK}
HERE=$(cd "$(dirname "$0")" && pwd)
rm -rf "$WORK" && mkdir -p "$WORK/scene" "$WORK/started" || exit 1
WORK=$(cd "$WORK" && pwd -P)
fail() { echo "FAIL: $*"; exit 1; }
cp "$HERE/panels/octa.slf" "$WORK/scene/octa.slf"
echo 'puts "wrote: [slide screenshot shots/octa.png]"; exit 0' >"$WORK/shoot.tcl"
mkdir -p "$WORK/started/shots"
(cd "$WORK/started" && env -u DISPLAY "$SLIDEVIEW" --headless --script ../shoot.tcl "$WORK/scene/octa.slf") \
  >"$WORK/out.txt" 2>&1 || fail "slideview failed: $(cat "$WORK/out.txt")"
[ -s "$WORK/started/shots/octa.png" ] || fail "no shots/octa.png in the folder slideview was started in"
[ -e "$WORK/scene/shots/octa.png" ] && fail "the screenshot went beside the scene"
grep -qxF "wrote: $WORK/started/shots/octa.png" "$WORK/out.txt" ||
  fail "slide screenshot did not return the absolute file: $(cat "$WORK/out.txt")"
echo PASS
