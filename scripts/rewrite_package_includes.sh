#!/usr/bin/env bash
# Rewrites the include directives of Fracas' packages from "<pkg>/X.hpp" to "fracas/<pkg>/X.hpp" (and <pkg>/X.hpp in
# angle brackets likewise), so that sources and installed headers name every Fracas header under one root, fracas/.
# Idempotent: a directive that already starts with fracas/ is left alone. Usage: scripts/rewrite_package_includes.sh [DIR...]
# (default: the source directories of the repository).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
[ $# -gt 0 ] || set -- src packages app tests bench
packages='boundaries|contact|driver|elasticity|faults|interfaces|mesh|output|stations'
grep -rlE --include='*.hpp' --include='*.cpp' --include='*.h' --include='*.cc' \
     "^[[:space:]]*#[[:space:]]*include[[:space:]]*[\"<](${packages})/" "$@" |
  while IFS= read -r file; do
    sed -i -E "s@^([[:space:]]*#[[:space:]]*include[[:space:]]*[\"<])(${packages})/@\1fracas/\2/@" "$file"
    echo "rewrote $file"
  done
