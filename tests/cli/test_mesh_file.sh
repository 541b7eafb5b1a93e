#!/usr/bin/env bash
# `slideview FILE.obj` (.ply .off .stl) opens the mesh under a subdivision node driven
# by slideui's subdivision panel (app/main/mesh_scene.h):
#   - a cube with crease tags on the rim of its top (the OpenSubdiv form 2/1/0, the
#     form without the string count 2/1, and a chain N/1/0) gives the exact
#     Catmull-Clark counts at levels 1 and 2, and the creases move the surface: at
#     level 1 the midpoint of a creased edge is a vertex (the sharp edge rule), which
#     it is not for the same cube without tags;
#   - the panel is there, with the subdivisions scale; an open mesh's warning names the
#     file (no line: the scene around the mesh is generated);
#   - a broken OBJ lists every bad line as file:line:column, capped at 100 printed.
set -uo pipefail
SLIDEVIEW=${1:?usage: test_mesh_file.sh SLIDEVIEW WORK}
SLIDEVIEW=$(cd "$(dirname "$SLIDEVIEW")" && pwd)/$(basename "$SLIDEVIEW")
WORK=${2:?usage: test_mesh_file.sh SLIDEVIEW WORK}
rm -rf "$WORK" && mkdir -p "$WORK" || exit 1
fail() { echo "FAIL: $*"; exit 1; }
run() { env -u DISPLAY "$SLIDEVIEW" "$@"; }

cube='v -1 -1 -1
v 1 -1 -1
v 1 1 -1
v -1 1 -1
v -1 -1 1
v 1 -1 1
v 1 1 1
v -1 1 1
f 1 4 3 2
f 5 6 7 8
f 1 2 6 5
f 2 3 7 6
f 3 4 8 7
f 4 1 5 8'
printf '%s\n' "$cube" >"$WORK/plain.obj"
# The top face (y = 1) is 3 4 8 7 (1-based): its rim, 0-based 2-3, 3-7, 7-6, 6-2.
printf '%s\n' "$cube" 't crease 2/1/0 2 3 10' 't crease 2/1 3 7 10' 't crease 3/1/0 7 6 2 10' >"$WORK/creased.obj"

stats() {  # FILE LEVEL -> "vertices edges facets" of sModel
  run --check --set "sModel(subdivisions)=$2" --stats - "$1" 2>"$WORK/err.txt" |
    python3 -c 'import json,sys; n=json.load(sys.stdin)["nodes"]["sModel"]; print(n["vertices"], n["edges"], n["facets"])'
}
for f in plain creased; do
  got=$(stats "$WORK/$f.obj" 1) || fail "$f.obj level 1: $(cat "$WORK/err.txt")"
  [ "$got" = "26 48 24" ] || fail "$f.obj level 1: expected 26 vertices, 48 edges, 24 facets; got $got"
  [ -s "$WORK/err.txt" ] && fail "$f.obj printed diagnostics: $(head -3 "$WORK/err.txt")"
  got=$(stats "$WORK/$f.obj" 2) || fail "$f.obj level 2"
  [ "$got" = "98 192 96" ] || fail "$f.obj level 2: expected 98 vertices, 192 edges, 96 facets; got $got"
done
echo "counts: level 1 26/48/24, level 2 98/192/96, with and without creases"

for f in plain creased; do
  run --set 'sModel(subdivisions)=1' --export "sModel=$WORK/$f-1.obj" "$WORK/$f.obj" 2>"$WORK/err.txt" ||
    fail "--export of $f.obj: $(cat "$WORK/err.txt")"
done
grep -qx 'v 0 1 -1' "$WORK/creased-1.obj" || fail "creased: the midpoint (0 1 -1) of the creased edge is not a level-1 vertex"
grep -qx 'v 0 1 -1' "$WORK/plain-1.obj" && fail "plain: (0 1 -1) is a level-1 vertex without any crease"
# Every crease edge stays sharp: the 4 rim edges become 8 creased edges at level 1.
n=$(grep -c '^t crease' "$WORK/creased-1.obj")
[ "$n" = 8 ] || fail "creased: expected 8 crease tags at level 1, got $n"
cmp -s "$WORK/creased-1.obj" "$WORK/plain-1.obj" && fail "the creases changed nothing"
echo "creases: the edge midpoint stays on the rim; 8 sharp edges at level 1"

# The panel: slideui's subdivision panel for sModel, with its subdivisions scale.
got=$(run --check --eval 'puts [winfo exists .slfWindow.panel.fsModel.scales.subdivisions]' "$WORK/plain.obj" 2>&1)
[ "$got" = 1 ] || fail "no subdivision panel with a subdivisions scale: $got"

# An open mesh: the subdivision's warning about its rim names the mesh file alone (the
# scene around it is generated: its lines would point into a text nobody wrote).
printf 'v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\n' >"$WORK/open.obj"
got=$(run --check "$WORK/open.obj" 2>&1 >/dev/null)
[ "$got" = "$WORK/open.obj: warning: subdivision sModel: 4 boundary edges: model facet 0" ] ||
  fail "open.obj: expected one warning naming the file without a line, got: $got"

# A broken OBJ: every bad line, located, and exit status 1.
printf 'v 0 0 0\nv 1 0 0\nv 0 1 x\nf 1 2 3\nf 1 2 9\nt crease 2/1/0 0 1 -3\nt crease 2 0 1\nvn 1\n' >"$WORK/broken.obj"
run --check "$WORK/broken.obj" >/dev/null 2>"$WORK/broken.txt"
status=$?
[ "$status" = 1 ] || fail "broken.obj: expected exit status 1, got $status"
b="$WORK/broken.obj"
for want in "$b:3:7: error: bad number 'x'" "$b:5:7: error: bad vertex index '9'" \
            "$b:6:20: error: 't crease': bad sharpness '-3' (a number >= 0 expected)" \
            "$b:7:10: error: 't crease' expects argument counts" "$b:8:1: error: 'vn' needs 3 numbers"; do
  grep -qF -- "$want" "$WORK/broken.txt" || fail "broken.obj: missing '$want' in: $(cat "$WORK/broken.txt")"
done
[ "$(wc -l <"$WORK/broken.txt")" = 5 ] || fail "broken.obj: expected 5 lines, got: $(cat "$WORK/broken.txt")"
# Many bad lines: 100 printed, the rest counted in one line.
{ echo 'v 0 0 0'; for i in $(seq 130); do echo 'f 1 2 3'; done; } >"$WORK/many.obj"
run --check "$WORK/many.obj" >/dev/null 2>"$WORK/many.txt"
[ "$(grep -c "many.obj:[0-9]*:5: error: bad vertex index '2'" "$WORK/many.txt")" = 100 ] ||
  fail "many.obj: expected 100 located errors, got: $(head -3 "$WORK/many.txt")"
grep -q "and 30 more diagnostics" "$WORK/many.txt" || fail "many.obj: no '... and 30 more' line: $(tail -1 "$WORK/many.txt")"
# Another format: the reader's first error, with its line.
printf 'OFF\n3 1 0\n0 0 0\n1 0 0\n' >"$WORK/short.off"
run --check "$WORK/short.off" >/dev/null 2>"$WORK/off.txt" && fail "short.off loaded"
grep -q "short.off:[0-9]*: error: " "$WORK/off.txt" || fail "short.off: no located error: $(cat "$WORK/off.txt")"
echo PASS
