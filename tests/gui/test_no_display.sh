#!/usr/bin/env bash
# Without an X display, `slideview scene.slf` (no --headless) says so in one line that
# suggests --headless, and exits 2 (bad usage). Needs no display, so it never skips.
source "$(dirname "$0")/gui_lib.sh"
gui_init "$@"

scene="$SRC/scenes/tetrahedron.slf"
env -u DISPLAY -u WAYLAND_DISPLAY "$SLIDEVIEW" "$scene" >"$WORK/out.txt" 2>"$WORK/err.txt" </dev/null
status=$?
note "status $status; stderr: $(cat "$WORK/err.txt")"
[ "$status" = 2 ] || fail "expected exit status 2, got $status"
[ "$(wc -l <"$WORK/err.txt")" = 1 ] || fail "expected exactly one line on stderr, got: $(cat "$WORK/err.txt")"
grep -q -- "--headless" "$WORK/err.txt" || fail "the message does not mention --headless"
grep -qi "display" "$WORK/err.txt" || fail "the message does not say that there is no display"
[ -s "$WORK/out.txt" ] && fail "nothing should go to stdout, got: $(cat "$WORK/out.txt")"

# The same scene with --headless works there: the suggestion is a real way out.
env -u DISPLAY "$SLIDEVIEW" --headless -o "$WORK/t.png" "$scene" >"$WORK/h.txt" 2>&1 ||
  { cat "$WORK/h.txt"; fail "--headless without a display failed"; }
[ -s "$WORK/t.png" ] || fail "--headless -o wrote no PNG"
# A scene with a Tk panel also loads without a display (Tk stand-ins), headless.
env -u DISPLAY "$SLIDEVIEW" --headless -o "$WORK/p.png" "$SRC/scenes/panel-mesh.slf" >"$WORK/p.txt" 2>&1 ||
  { cat "$WORK/p.txt"; fail "panel-mesh.slf --headless without a display failed"; }
[ -s "$WORK/p.txt" ] && fail "panel-mesh.slf headless should print nothing, got: $(cat "$WORK/p.txt")"
# --stats - is the JSON alone on stdout, whatever the scene prints (it goes to stderr).
printf 'tclinit { puts "reading stl file" }\nmesh m vertex a (0 0 0) endvertex vertex b (1 0 0) endvertex vertex c (0 1 0) endvertex facet f (a b c) endfacet endmesh\n' >"$WORK/prints.slf"
env -u DISPLAY "$SLIDEVIEW" --check --stats - "$WORK/prints.slf" >"$WORK/stats.json" 2>"$WORK/stats.err" || fail "--check --stats - failed: $(cat "$WORK/stats.err")"
python3 -c 'import json,sys; d=json.load(open(sys.argv[1])); assert d["nodes"]["m"]["facets"] == 1' "$WORK/stats.json" ||
  fail "--stats - is not the JSON alone: $(head -c 200 "$WORK/stats.json")"
grep -q "reading stl file" "$WORK/stats.err" || fail "the scene's output went missing"

# A mesh file is viewed as a scene that imports it (not parsed as SLIDE text): the
# tetrahedron exported as OBJ comes back as one object of 4 facets, with no diagnostic.
env -u DISPLAY "$SLIDEVIEW" --export mTetra="$WORK/tetra.obj" "$scene" >/dev/null 2>&1 || fail "--export mTetra failed"
env -u DISPLAY "$SLIDEVIEW" --check --stats - "$WORK/tetra.obj" >"$WORK/obj.json" 2>"$WORK/obj.err" || fail "--check tetra.obj failed: $(cat "$WORK/obj.err")"
[ -s "$WORK/obj.err" ] && fail "viewing tetra.obj printed diagnostics: $(head -3 "$WORK/obj.err")"
python3 -c 'import json,sys; d=json.load(open(sys.argv[1])); assert d["nodes"]["model"]["facets"] == 4, d["nodes"]' "$WORK/obj.json" ||
  fail "tetra.obj did not load as one object of 4 facets"

# --define sets a variable before tclinit: the terrain scene reads iPoints there once.
env -u DISPLAY "$SLIDEVIEW" --check --define iPoints=50 --stats - "$SRC/scenes/terrain-random.slf" >"$WORK/def.json" 2>/dev/null
python3 -c 'import json,sys; d=json.load(open(sys.argv[1])); assert d["nodes"]["oTerrain"]["vertices"] == 50, d["nodes"]["oTerrain"]' "$WORK/def.json" ||
  fail "--define iPoints=50 did not reach the scene's tclinit"

# Diagnostics are capped at 100 lines, then counted once.
i=0; : >"$WORK/many.slf"
while [ $i -lt 130 ]; do echo "point p$i ( 1 2 ) endpoint" >>"$WORK/many.slf"; i=$((i + 1)); done
env -u DISPLAY "$SLIDEVIEW" --check "$WORK/many.slf" >/dev/null 2>"$WORK/many.err"
[ "$(wc -l <"$WORK/many.err")" = 101 ] || fail "expected 100 diagnostics and one summary line, got $(wc -l <"$WORK/many.err") lines"
grep -q "and 30 more diagnostics" "$WORK/many.err" || fail "the summary line is missing: $(tail -1 "$WORK/many.err")"

# A usage error is its one line and a pointer to --help, not the whole help.
env -u DISPLAY "$SLIDEVIEW" --boundary maybe "$scene" >"$WORK/u.txt" 2>&1
status=$?
[ "$status" = 2 ] || fail "a usage error should exit 2, got $status"
[ "$(wc -l <"$WORK/u.txt")" = 2 ] || fail "a usage error should print 2 lines, got: $(cat "$WORK/u.txt")"
grep -q -- "--boundary: expected on or off; got 'maybe'" "$WORK/u.txt" || fail "the usage error does not say what was wrong: $(cat "$WORK/u.txt")"
grep -q -- "--help" "$WORK/u.txt" || fail "the usage error does not point at --help"
note "PASS"
