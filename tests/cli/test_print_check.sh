#!/usr/bin/env bash
# --print-check: one line per drawn mesh, exit 0 only when every one is printable.
# Passes on closed offset shells and a closed subdivision; fails, naming the problem,
# on an open surface, on a self-intersecting offset, and on a solid turned inside out.
set -uo pipefail
bin=${1:?binary} work=${2:?work folder}
src=$(cd "$(dirname "$0")/../.." && pwd)
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1
fail() { echo "FAIL: $*"; exit 1; }
check() {  # check EXPECTED_STATUS PATTERN ARGS...: runs --print-check, greps its output
  local want=$1 pattern=$2
  shift 2
  out=$("$bin" --print-check "$@" 2>/dev/null)
  local got=$?
  echo "$out"
  [ "$got" = "$want" ] || fail "exit $got, not $want, for $*"
  grep -Eq "$pattern" <<<"$out" || fail "no line matching '$pattern' for $*"
}

# A closed offset shell of the octahedron (height and width set, no fold).
check 0 '^offset oOffset: printable; 16 facets, volume 1\.2[0-9]*, thinnest wall 0\.17' \
  --set 'oOffset(height)=0.3' --set 'oOffset(width)=0.1' "$src/scenes/offset-octahedron.slf"
check 0 '^subdivision oDemo: printable; 192 facets' "$src/scenes/demo.slf"
# Open: the terrain is a sheet.
check 1 '^terrain oTerrain: NOT printable: [0-9]+ boundary edges \(not closed\)' "$src/scenes/terrain-random.slf"
# The ribbon's shell: thin but whole at its own height; two units high it folds through
# itself where the band curls (the offset node warns of 127 pairs too). Two is the
# panel slider's maximum: with a display, a real Tk scale clamps larger values.
check 0 '^offset oRibbonOffset: printable; 592 facets' "$src/scenes/offset-ribbon.slf"
check 1 '^offset oRibbonOffset: NOT printable: 127 self-intersecting facet pairs' \
  --set 'oRibbonOffset(height)=2' --set 'oRibbonOffset(width)=0.3' "$src/scenes/offset-ribbon.slf"
# Inside out: a tetrahedron whose four faces all turn inwards (counter-clockwise seen
# from inside), then the same with every face reversed.
cat >inside-out.slf <<'SLF'
point a (0 0 0) endpoint  point b (1 0 0) endpoint  point c (0 1 0) endpoint  point d (0 0 1) endpoint
face f1 (a b c) endface  face f2 (a d b) endface  face f3 (b d c) endface  face f4 (a c d) endface
object tet (f1 f2 f3 f4) endobject
SLF
check 1 '^object tet: NOT printable: inside out \(negative volume\); 4 facets, volume -0\.1667' inside-out.slf
sed -i 's/(a b c)/(a c b)/; s/(a d b)/(a b d)/; s/(b d c)/(b c d)/; s/(a c d)/(a d c)/' inside-out.slf
check 0 '^object tet: printable; 4 facets, volume 0\.1667, thinnest wall 0\.333' inside-out.slf
echo PASS
