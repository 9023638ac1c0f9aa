#!/usr/bin/env bash
# Installs Fracas' Debian packages (idempotent), then configures and builds into build/ (incremental).
# Usage: scripts/setup.sh [extra cmake arguments]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/scripts/install-deps.sh"
cmake -S "$root" -B "$root/build" -DCMAKE_BUILD_TYPE=Release "$@" > "$root/build-configure.log" \
  || { cat "$root/build-configure.log"; exit 1; }
cmake --build "$root/build" -j "${FRACAS_JOBS:-2}"
