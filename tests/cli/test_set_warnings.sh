#!/usr/bin/env bash
# --set NAME=VALUE takes effect or says why not (tcl/set_watch.h): a value nothing read
# after it was set is a warning naming it and why; one the scene reads is silent.
set -uo pipefail
SLIDEVIEW=${1:?usage: test_set_warnings.sh SLIDEVIEW WORK}
SLIDEVIEW=$(cd "$(dirname "$SLIDEVIEW")" && pwd)/$(basename "$SLIDEVIEW")
WORK=${2:?usage: test_set_warnings.sh SLIDEVIEW WORK}
HERE=$(cd "$(dirname "$0")" && pwd)
SCENES="$HERE/../../scenes"
rm -rf "$WORK" && mkdir -p "$WORK" || exit 1
fail() { echo "FAIL: $*"; exit 1; }
run() { env -u DISPLAY "$SLIDEVIEW" --check "$@" 2>&1 >/dev/null; }

# Read by a dynamic value: silent. Bound to nothing (facetsmax has no control and no
# field reads it in demo.slf) and a variable nobody reads: named.
out=$(run --set 'oDemo(subdivisions)=2' --set 'oDemo(facetsmax)=5' --set nobody=1 "$SCENES/demo.slf")
[ "$(echo "$out" | grep -c .)" = 2 ] || fail "expected 2 warnings, got: $out"
echo "$out" | grep -qF -- "--set oDemo(facetsmax)=5: nothing read oDemo(facetsmax) after it was set" || fail "facetsmax: $out"
echo "$out" | grep -qF -- "--set nobody=1: nothing read nobody after it was set (no dynamic value" || fail "nobody: $out"
# A plain variable tclinit reads once (terrain-random.slf: iPoints) took the value: silent.
out=$(run --set iPoints=40 "$SCENES/terrain-random.slf")
[ -z "$out" ] || fail "iPoints: $out"
# An element a tclinit looks for before --set applies (it does not exist then): the
# warning says so and to use --define, which then works.
cat >"$WORK/cfg.slf" <<'SLF'
tclinit {
  array set cfg {z 0}
  if {[info exists cfg(k)]} { set k $cfg(k) } else { set k 1 }
}
point p ({expr $k} 0 0) endpoint
SLF
out=$(run --set 'cfg(k)=3' "$WORK/cfg.slf")
echo "$out" | grep -qF -- "--set cfg(k): 'cfg' has no element 'k' (it has z); a tclinit read it before --set applies: use --define cfg(k)=3; set anyway" ||
  fail "cfg(k): $out"
out=$(run --define 'cfg(k)=3' --eval 'if {$k != 3} { error "k is $k" }' "$WORK/cfg.slf")
[ -z "$out" ] || fail "--define cfg(k)=3: $out"
echo PASS
