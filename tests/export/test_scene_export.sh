#!/usr/bin/env bash
# usage: test_scene_export.sh CHECK SCENE SLIDEVIEW SOURCE_DIR WORK_DIR
#   pov_render SCENE     export SCENE (scenes/SCENE.slf) as .pov at 200x150, render it
#                        with POV-Ray and compare the silhouette with slideview's own
#                        headless picture (mask_compare.py: >= 95% of the pixels agree)
#   assimp_counts SCENE  export .glb .obj .stl and read them with `assimp info`: faces,
#                        meshes, nodes and vertices as the --stats JSON implies
#   frame_sequence       --frames 3 with -o and --export-scene %d patterns: one file per
#                        frame, numbered from 0, moving with SLF_TIME
#   tcl_command          `slide export-scene` from a --script
#   bad_names            an unknown extension and an unwritable file: one line each
set -u
check=$1 scene=$2 slideview=$3 src=$4 work=$5
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
rm -rf "$work" && mkdir -p "$work"
fail() { echo "FAIL: $*" >&2; exit 1; }
need() { command -v "$1" >/dev/null || fail "$1 is not installed (scripts/setup installs it)"; }
export -n DISPLAY

# demo.slf draws its control mesh (yellow lines, no surface): not in the export, so
# not in the picture compared either. The red boundary highlight likewise.
scene_args=()
case $scene in
  demo) scene_args=(--set 'oDemo(drawcontrols)=0') ;;
esac

# Triangles per facet of the scene's drawn node: Catmull-Clark levels are quads.
node_and_split() {
  case $scene in
    demo) echo "oDemo 2" ;;
    octahedron) echo "oOctahedron 1" ;;
    *) fail "no expectations for scene '$scene'" ;;
  esac
}

case $check in
pov_render)
  need povray
  base=$work/$scene
  "$slideview" --headless --size 200x150 --boundary off "${scene_args[@]}" -o "$base-ours.png" \
      --export-scene "$base.pov" "$src/scenes/$scene.slf" || fail "slideview failed"
  [ -s "$base.pov" ] || fail "no $base.pov"
  start=$(date +%s%N)
  povray +W200 +H150 -D -V File_Gamma=1 +O"$base-pov.png" "$base.pov" >"$work/povray.log" 2>&1 ||
    { tail -20 "$work/povray.log" >&2; fail "povray could not render $base.pov"; }
  end=$(date +%s%N)
  echo "povray: $(( (end - start) / 1000000 )) ms for $(stat -c %s "$base.pov") bytes of .pov"
  grep -i "warning" "$work/povray.log" | head -5
  python3 "$here/mask_compare.py" "$base-ours.png" "$base-pov.png" 0.95 0.85 || fail "silhouettes differ"
  ;;
assimp_counts)
  need assimp
  base=$work/$scene
  "$slideview" --check "${scene_args[@]}" --stats "$base.json" --export-scene "$base.glb" --export-scene "$base.obj" \
      --export-scene "$base.stl" "$src/scenes/$scene.slf" || fail "slideview failed"
  read -r node split <<<"$(node_and_split)"
  for f in glb obj stl; do
    assimp info "$base.$f" >"$base.$f.info" 2>&1 || { cat "$base.$f.info" >&2; fail "assimp cannot read $base.$f"; }
  done
  python3 - "$base" "$node" "$split" <<'PY' || fail "counts differ"
import json, re, sys
base, node, split = sys.argv[1], sys.argv[2], int(sys.argv[3])
stats = json.load(open(base + ".json"))["nodes"][node]
def info(ext):
    text = open(base + "." + ext + ".info").read()
    get = lambda k: int(re.search(r"^" + k + r":\s+(\d+)", text, re.M).group(1))
    return {k: get(k) for k in ("Nodes", "Meshes", "Vertices", "Faces", "Cameras", "Lights")}
obj_v = sum(1 for line in open(base + ".obj") if line.startswith("v "))
faces = split * stats["facets"]
glb, obj, stl = info("glb"), info("obj"), info("stl")
print("stats:", node, stats["vertices"], "vertices", stats["facets"], "facets;", "obj v lines:", obj_v)
print("glb:", glb); print("obj:", obj); print("stl:", stl)
problems = []
def expect(what, got, want):
    if got != want: problems.append(f"{what}: {got}, expected {want}")
for name, d in (("glb", glb), ("obj", obj), ("stl", stl)):
    expect(name + " faces", d["Faces"], faces)
    expect(name + " meshes", d["Meshes"], 1)  # one drawn surface with one material
expect("stl vertices", stl["Vertices"], 3 * faces)  # STL has no shared vertices
# glTF keeps the drawn vertices: the node's own, plus the copies the tessellator makes
# where sharp edges meet (none in the octahedron); the OBJ writes the same ones.
expect("glb vertices = obj v lines", glb["Vertices"], obj_v)
if node == "oOctahedron": expect("glb vertices", glb["Vertices"], stats["vertices"])
if glb["Vertices"] < stats["vertices"]: problems.append("glb has fewer vertices than the node")
expect("obj vertices", obj["Vertices"], obj_v)
expect("glb cameras", glb["Cameras"], 1)
# assimp's root node is the scene's node "slideview", holding the surface, the camera
# and the lights that are not ambient (the demo has two, the default view one).
lights = 2 if node == "oDemo" else 1
expect("glb lights", glb["Lights"], lights)
expect("glb nodes", glb["Nodes"], 1 + 1 + 1 + lights)
if problems: sys.exit("\n".join(problems))
PY
  ;;
frame_sequence)
  need povray
  cat >"$work/moving.slf" <<SLF
include "$src/scenes/octahedron.slf"
group gWorld
  instance oOctahedron translate ({expr \$SLF_TIME} 0 0) endinstance
  instance oOctahedron translate (-3 0 0) endinstance
endgroup
SLF
  (cd "$work" && "$slideview" --frames 3 --dt 0.5 --size 64x48 -o 'shot-%04d.png' --export-scene 'f-%02d.pov' \
      --export-scene 'last.stl' moving.slf) || fail "slideview failed"
  for n in 0 1 2; do
    [ -s "$work/shot-000$n.png" ] || fail "no shot-000$n.png"
    [ -s "$work/f-0$n.pov" ] || fail "no f-0$n.pov"
  done
  [ ! -e "$work/shot-0003.png" ] || fail "a fourth frame was written"
  [ -s "$work/last.stl" ] || fail "the name without a pattern was not written once"
  # SLF_TIME moved the octahedron by 0.5 per frame: the matrices say so.
  grep -q "matrix <1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0>" "$work/f-00.pov" || fail "frame 0 not at x = 0"
  grep -q "matrix <1, 0, 0, 0, 1, 0, 0, 0, 1, 1, 0, 0>" "$work/f-02.pov" || fail "frame 2 not at x = 1"
  ! cmp -s "$work/shot-0000.png" "$work/shot-0002.png" || fail "frames 0 and 2 have the same picture"
  ;;
tcl_command)
  cat >"$work/export.tcl" <<'TCL'
slide export-scene out.glb
if {![catch {slide export-scene out.dae} msg]} { puts stderr "no error for .dae"; exit 3 }
puts stderr "refused: $msg"
exit 0
TCL
  cp "$src/scenes/octahedron.slf" "$work/"
  "$slideview" --headless --size 64x48 --script "$work/export.tcl" "$work/octahedron.slf" 2>"$work/err" ||
    { cat "$work/err" >&2; fail "the script failed"; }
  [ -s "$work/out.glb" ] || fail "slide export-scene wrote no out.glb (beside the scene)"
  grep -q "refused: slide export-scene: '.*out.dae': unknown scene format (expected .pov, .glb, .obj, .stl or .rib)" "$work/err" ||
    { cat "$work/err" >&2; fail "wrong message for out.dae"; }
  ;;
bad_names)
  "$slideview" --check --export-scene "$work/x.dae" "$src/scenes/octahedron.slf" 2>"$work/err1"
  [ $? -eq 2 ] || fail "an unknown extension is not a usage error"
  # The line that says it (main adds the usage hint below it).
  head -1 "$work/err1" | grep -q "^slideview: --export-scene: '.*x.dae': unknown scene format (expected .pov, .glb, .obj, .stl or .rib)$" ||
    { cat "$work/err1" >&2; fail "message for x.dae"; }
  "$slideview" --check --export-scene "$work/missing/x.pov" "$src/scenes/octahedron.slf" 2>"$work/err2"
  [ $? -eq 1 ] || fail "an unwritable file does not fail the run"
  [ "$(wc -l <"$work/err2")" -eq 1 ] && grep -q "cannot write '$work/missing/x.pov'" "$work/err2" ||
    { cat "$work/err2" >&2; fail "message for missing/x.pov"; }
  "$slideview" --check --export-scene "$work/x-%d-%d.pov" "$src/scenes/octahedron.slf" 2>"$work/err3"
  [ $? -eq 2 ] || fail "two frame numbers are not a usage error"
  ;;
*) fail "unknown check '$check'" ;;
esac
echo "ok: $check $scene"
