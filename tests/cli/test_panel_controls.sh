#!/usr/bin/env bash
# Every control of every panel slideui generates acts (issue 17): for each kind
# CreateSLIDE<Kind>UI makes (tcl/lib/slideui/nodes.tcl), a scene in panels/ binds every
# field of the panel to its node; panel_controls.tcl then operates each control the
# panel shows (`slide implemented KIND FIELD` decides which), one at a time, headless,
# and writes the picture and the result's counts after each. A control is inert when
# neither the picture (ImageMagick's count of differing pixels) nor the counts
# (vertices, edges, facets, boundary edges, genus, bbox, ...) differ from the start.
# Exceptions, checked the other way round:
#   - shading SLF_FLAT must look exactly like the start, SLF_INHERIT, which resolves to
#     SLF_FLAT at the top of the scene;
#   - the terrain's and the generalface's type, accuracy and random choose how the
#     (constrained) Delaunay triangulation is computed, not what it is: it is unique for
#     points in general position, so every choice must give exactly the start's picture
#     and counts (all six algorithms and three arithmetics agree). Their effect is the
#     work done: for the terrain, the incremental types' flips and location steps
#     (delaunay_flips, delaunay_walk_steps in the stats) must differ from divide and
#     conquer's. Likewise a Voronoi diagram drawn as the dual of one of the three
#     Delaunay algorithms' triangulations (voronoi 1, 2, 3) is the same picture.
# And two choices of one radio group must not give the same result (a choice that only
# repeats another, as SLF_VORONOI_PLANES did for the generalface, which draws cones for
# it), except for those ways of computing one result.
set -uo pipefail
SLIDEVIEW=${1:?usage: test_panel_controls.sh SLIDEVIEW WORK}
SLIDEVIEW=$(cd "$(dirname "$SLIDEVIEW")" && pwd)/$(basename "$SLIDEVIEW")
WORK=${2:?usage: test_panel_controls.sh SLIDEVIEW WORK}
HERE=$(cd "$(dirname "$0")" && pwd)
rm -rf "$WORK" && mkdir -p "$WORK" || exit 1
command -v compare >/dev/null || { echo "FAIL: ImageMagick's compare is needed"; exit 1; }
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }

# The kinds the library makes panels for, read from its own list.
kinds=$(sed -n '/^foreach ::slideui::kind {/,/}/p' "$HERE/../../tcl/lib/slideui/nodes.tcl" |
        tr -d '{}\\' | sed 's/foreach ::slideui::kind//' | tr -s ' \n' ' ')
[ -n "$kinds" ] || { echo "FAIL: no kinds found in nodes.tcl"; exit 1; }
echo "kinds: $kinds"

differing() { compare -metric AE "$1" "$2" null: 2>&1 | cut -d' ' -f1; }

total=0
for kind in $kinds; do
  scene="$HERE/panels/$(echo "$kind" | tr 'A-Z' 'a-z').slf"
  [ -f "$scene" ] || { fail "$kind: no test scene $scene"; continue; }
  out="$WORK/$kind"
  mkdir -p "$out"
  # No display: the Tk stand-ins, whatever the environment has.
  SLV_PANEL_OUT=$out env -u DISPLAY "$SLIDEVIEW" --headless --script "$HERE/panel_controls.tcl" "$scene" \
    >"$out/log.txt" 2>&1
  status=$?
  [ "$status" = 0 ] || { fail "$kind: slideview exited $status: $(head -5 "$out/log.txt")"; continue; }
  grep -q "error" "$out/log.txt" && fail "$kind: the run reported errors: $(grep error "$out/log.txt" | head -3)"
  [ -s "$out/controls.txt" ] || { fail "$kind: the panel showed no controls"; continue; }
  n=$(differing "$out/again.png" "$out/default.png")
  [ "$n" = 0 ] && cmp -s "$out/again.txt" "$out/default.txt" ||
    fail "$kind: after every control was put back the scene differs from its start ($n pixels)"
  while read -r i field value; do
    total=$((total + 1))
    px=$(differing "$out/$i.png" "$out/default.png")
    if cmp -s "$out/$i.txt" "$out/default.txt"; then counts=same; else counts=changed; fi
    echo "$kind $field=$value: $px pixels differ, counts $counts"
    if cmp -s "$out/$i.work" "$out/default.work"; then work=same; else work=changed; fi
    if [ "$field" = shading ] && [ "$value" = 2 ]; then  # SLF_FLAT = what SLF_INHERIT gives
      [ "$px" = 0 ] || fail "$kind shading=SLF_FLAT differs from SLF_INHERIT (the top default is FLAT)"
    elif [[ "$kind" =~ ^(Terrain|GeneralFace)$ && "$field" =~ ^(type|accuracy|random)$ ]]; then
      echo "  (how it is computed; work $work)"
      [ "$px" = 0 ] && [ "$counts" = same ] ||
        fail "$kind $field=$value gives another triangulation than the start: the algorithms disagree"
      if [ "$kind" = Terrain ] && [ "$field" = type ] && [ "$value" -le 2 ] && [ "$work" = same ]; then
        fail "Terrain type=$value (incremental) did the same work as the start (divide and conquer)"
      fi
    elif [ "$px" = 0 ] && [ "$counts" = same ]; then
      fail "$kind $field=$value changes neither the picture nor the counts: an inert control"
    fi
  done <"$out/controls.txt"
  # Choices of one field, pairwise.
  while read -r i field value; do
    while read -r j field2 value2; do
      [ "$j" -gt "$i" ] && [ "$field2" = "$field" ] || continue
      [[ "$kind" =~ ^(Terrain|GeneralFace)$ && "$field" =~ ^(type|accuracy|random)$ ]] && continue
      [ "$field" = voronoi ] && [ "$value" -le 3 ] && [ "$value2" -le 3 ] && continue
      if cmp -s "$out/$i.png" "$out/$j.png" && cmp -s "$out/$i.txt" "$out/$j.txt"; then
        fail "$kind $field=$value and $field=$value2 give the same result: one of them is not needed"
      fi
    done <"$out/controls.txt"
  done <"$out/controls.txt"
done
echo "$total control settings tested"
[ "$total" -gt 50 ] || fail "only $total control settings were tested"
[ "$failures" = 0 ] || { echo "$failures failures"; exit 1; }
echo PASS
