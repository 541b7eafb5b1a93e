#!/usr/bin/env bash
# docs/architecture.md shows real code: every code line of its ```cpp blocks (comments
# and blank lines aside) must stand, as written, in a file under core/. Fails, naming
# the line, when the tree and the page drift apart.
set -euo pipefail
root=${1:?usage: architecture_doc_code.sh SOURCE_ROOT}
cd "$root"
missing=0
checked=0
while IFS= read -r line; do
  code=$(printf '%s' "$line" | sed -e 's/^[[:space:]]*//' -e 's/[[:space:]]*$//')
  case "$code" in ''|//*) continue ;; esac
  checked=$((checked + 1))
  if ! grep -rqF --include='*.cpp' --include='*.h' -- "$code" core; then
    echo "docs/architecture.md: not in core/: $code"
    missing=$((missing + 1))
  fi
done < <(awk '/^```cpp/{on=1; next} /^```/{on=0} on' docs/architecture.md)
echo "$checked code lines checked, $missing missing"
[ "$missing" -eq 0 ] && [ "$checked" -gt 20 ]
