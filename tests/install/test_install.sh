#!/bin/sh
# test_install.sh CMAKE BUILD_DIR
set -eu
cmake=$1 build=$2
prefix=$(mktemp -d)
trap 'rm -rf "$prefix"' EXIT
"$cmake" --install "$build" --prefix "$prefix" >"$prefix.log" 2>&1 || { cat "$prefix.log"; exit 1; }
rm -f "$prefix.log"
for f in bin/slideview share/slideview/tcl/lib/slideui/pkgIndex.tcl share/slideview/scenes/demo.slf \
         share/man/man1/slideview.1 share/applications/slideview.desktop share/doc/slideview/usage.md; do
  [ -e "$prefix/$f" ] || { echo "FAIL: $f was not installed"; exit 1; }
done
# From an unrelated folder, without the environment variable: the Tcl library found is
# the installed one, and the panel-driven demo renders without a diagnostic.
cd /
env -u DISPLAY -u SLV_TCL_LIB_DIR "$prefix/bin/slideview" -v --headless -o "$prefix/demo.png" \
  "$prefix/share/slideview/scenes/demo.slf" 2>"$prefix/run.err" || { cat "$prefix/run.err"; exit 1; }
grep -q "Tcl library $prefix/share/slideview/tcl/lib" "$prefix/run.err" ||
  { echo "FAIL: the installed binary did not use the installed Tcl library:"; cat "$prefix/run.err"; exit 1; }
if grep -E "error|warning" "$prefix/run.err"; then echo "FAIL: diagnostics"; exit 1; fi
[ -s "$prefix/demo.png" ] || { echo "FAIL: no picture"; exit 1; }
# Moved elsewhere as a whole (a relocated prefix, the build tree not where the binary
# was built to expect anything): it finds its library relative to itself, and renders a
# scene that lives in a third, unrelated folder.
moved=$(mktemp -d)
trap 'rm -rf "$prefix" "$moved"' EXIT
mv "$prefix"/* "$moved"/
mkdir "$moved/elsewhere" && cp "$moved/share/slideview/scenes/demo.slf" "$moved/elsewhere/mine.slf" &&
  cp "$moved/share/slideview/scenes/tetrahedron.slf" "$moved/elsewhere/"  # demo.slf includes it
cd "$moved/elsewhere"
env -u DISPLAY -u SLV_TCL_LIB_DIR "$moved/bin/slideview" -v --headless -o mine.png mine.slf 2>run.err ||
  { cat run.err; exit 1; }
grep -q "Tcl library $moved/share/slideview/tcl/lib" run.err ||
  { echo "FAIL: the moved binary did not find the Tcl library beside itself:"; cat run.err; exit 1; }
[ -s mine.png ] || { echo "FAIL: no picture from the moved prefix"; exit 1; }
cmp -s mine.png "$moved/demo.png" || { echo "FAIL: the moved prefix rendered the demo differently"; exit 1; }
cd /
# The man page is valid roff where a formatter is installed (groff warns on errors).
if command -v groff >/dev/null 2>&1; then
  w=$(groff -man -Tutf8 -ww "$moved/share/man/man1/slideview.1" 2>&1 >/dev/null)
  [ -z "$w" ] || { echo "FAIL: the man page: $w"; exit 1; }
fi
echo PASS
