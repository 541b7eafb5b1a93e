#!/usr/bin/env bash
# The users of qe::MeshAccess (raw writes to the kernel's arrays) are listed in one
# place, the header's comment, and kept few: this fails when a file uses it without
# being listed there, or is listed without using it (code lines only: a comment may
# name it).
set -euo pipefail
root=${1:?usage: mesh_access_users.sh SOURCE_ROOT}
cd "$root"
header=core/quadedge/mesh_access.h
listed=$(sed -n 's#^//   \(core/[^ ]*\).*#\1#p' "$header" | sort)
used=$(grep -rlE --include='*.cpp' --include='*.h' '^[^/]*MeshAccess' core app tcl \
       | grep -v -e "^$header\$" -e '^core/quadedge/mesh.h$' | sort)
if [ "$listed" != "$used" ]; then
  echo "MeshAccess users differ from the list in $header:"
  diff <(echo "$listed") <(echo "$used") || true
  exit 1
fi
echo "MeshAccess: $(echo "$listed" | wc -l) users, as listed"
