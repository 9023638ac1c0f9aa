#!/usr/bin/env bash
# Sets up, builds and runs the whole test suite (ctest; labels: unit, physics, mpi, app, input, restart,
# install). Extra arguments go to ctest, e.g. scripts/run-tests.sh -L physics
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/scripts/setup.sh"
cd "$root/build"
ctest --output-on-failure -j "${FRACAS_JOBS:-2}" "$@"
