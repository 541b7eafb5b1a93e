#!/usr/bin/env bash
# Whole scenes exported as RIB through `slfwin handleWriteRIB` (what the movie panel's
# WriteRib calls), each file read back by the independent checker (rib_check): the
# seed's subdivision table (every scheme of scenes/subdivision-octahedron.slf), the
# demo, and three corpus scenes; then the corpus movie writes one file per frame with
# the gears turned.
set -uo pipefail
bin=${1:?slideview} check=${2:?rib_check} work=${3:?work folder}
src=$(cd "$(dirname "$0")/../../.." && pwd)
corpus="$src/../shared/slide_corpus/UI_SLIDE/reference_slf"
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1
fail() { echo "FAIL: $*"; exit 1; }
echo 'slfwin handleWriteRIB' >write.tcl
rib() {  # rib NAME SCENE [ARGS...]: one RIB of the scene's first frame as NAME.rib
  local name=$1 scene=$2
  shift 2
  rm -f ./*-0001.rib
  env -u DISPLAY "$bin" --headless --size 160x120 "$@" --script write.tcl -o /dev/null "$scene" >/dev/null 2>&1
  local f
  f=$(ls ./*-0001.rib 2>/dev/null | head -1)
  [ -n "$f" ] || fail "$name: no RIB written"
  mv "$f" "$name.rib"
  "$check" "$name.rib" >"$name.check" || { cat "$name.check"; fail "$name.rib is not valid RIB"; }
}
count() { awk -v k="$2" '$2 == k { print $3 }' "$1.check"; }

# Catmull-Clark (5) and Loop (3) go out as SubdivisionMesh, the other schemes as polygons.
for t in 0 1 2 3 4 5 6; do
  rib "table-$t" "$src/scenes/subdivision-octahedron.slf" --set "oSubdivision(type)=$t" --set "oSubdivision(subdivisions)=2"
  sub=$(count "table-$t" SubdivisionMesh)
  case $t in
    3|5) [ "${sub:-0}" = 1 ] || fail "type $t: expected one SubdivisionMesh, found ${sub:-0}" ;;
    *) [ -z "$sub" ] && [ -n "$(count "table-$t" PointsPolygons)" ] || fail "type $t: expected PointsPolygons only" ;;
  esac
done
grep -q 'SubdivisionMesh "loop"' table-3.rib || fail "Loop is not written as loop"
grep -q 'SubdivisionMesh "catmull-clark"' table-5.rib || fail "Catmull-Clark is not written as catmull-clark"

rib demo "$src/scenes/demo.slf"
[ "$(count demo LightSource)" = 3 ] || fail "demo: expected its 3 lights"
[ "$(count demo tag:corner)" = 1 ] || fail "demo: the tetrahedron's corner vertex is not tagged"

if [ -d "$corpus" ]; then
  for s in CS284/GearMovie.slf; do
    rib "corpus-$(basename "$s" .slf)" "$corpus/$s"
  done
  n=0
  for s in $(cd "$corpus" && ls -- */*.slf | head -40); do
    [ "$n" -ge 3 ] && break
    name="corpus-$(basename "$s" .slf)"
    rm -f ./*-0001.rib
    env -u DISPLAY "$bin" --headless --size 160x120 --script write.tcl -o /dev/null "$corpus/$s" >/dev/null 2>&1
    f=$(ls ./*-0001.rib 2>/dev/null | head -1)
    [ -n "$f" ] || continue
    mv "$f" "$name.rib"
    grep -q 'PointsPolygons\|SubdivisionMesh' "$name.rib" || continue  # a scene that draws nothing
    "$check" "$name.rib" >"$name.check" || { cat "$name.check"; fail "$name.rib ($s) is not valid RIB"; }
    echo "corpus $s: $(count "$name" PointsPolygons) PointsPolygons, $(count "$name" SubdivisionMesh) SubdivisionMesh"
    n=$((n + 1))
  done
  [ "$n" -ge 3 ] || fail "fewer than 3 corpus scenes exported"

  # The movie: record on, play, 6 frames: 6 numbered files, the gears turned.
  rm -f GearMovie-*.rib
  printf 'set rib_record 1\nPlayMovie rib\n' >play.tcl
  env -u DISPLAY "$bin" --headless --frames 6 --script play.tcl -o /dev/null "$corpus/CS284/GearMovie.slf" >/dev/null 2>&1
  files=$(ls GearMovie-*.rib 2>/dev/null | wc -l)
  [ "$files" = 6 ] || fail "the movie wrote $files RIB files, not 6"
  "$check" GearMovie-*.rib >movie.check || { cat movie.check; fail "a movie frame is not valid RIB"; }
  for i in 1 2 3 4 5; do
    a=$(printf 'GearMovie-%04d.rib' "$i") b=$(printf 'GearMovie-%04d.rib' $((i + 1)))
    cmp -s <(grep ConcatTransform "$a") <(grep ConcatTransform "$b") && fail "$b has the gears where $a has them"
  done
  echo "movie: 6 RIB files, the gears turned in each"
else
  echo "no corpus beside the project: the corpus part is skipped"
fi
echo PASS
