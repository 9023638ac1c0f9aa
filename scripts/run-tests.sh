#!/usr/bin/env bash
# Sets up, builds and runs the whole test suite (ctest; labels: unit, physics, mpi, app, input, restart,
# reliability, stability, install), then the kernel portability tests (Serial against OpenMP,
# scripts/run-portability-tests.sh; the first run builds an OpenMP Kokkos from Debian's source package, later runs
# reuse it; FRACAS_PORTABILITY=0 skips them).
# Extra arguments go to ctest, e.g. scripts/run-tests.sh -L physics
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/scripts/setup.sh"
(cd "$root/build" && ctest --output-on-failure -j "${FRACAS_JOBS:-2}" "$@")
if [ "${FRACAS_PORTABILITY:-1}" != 0 ]; then
  "$root/scripts/run-portability-tests.sh"
fi
