#!/usr/bin/env bash
# Kernel portability (Serial against OpenMP): builds or reuses the OpenMP + Serial Kokkos of
# scripts/build-openmp-kokkos.sh, builds tests/portability against it into build-portability/, and runs the
# tests at 1 and 2 OpenMP threads. With --bench, also the kernel benchmark at 1 and 2 threads, printing the
# OpenMP / Serial throughput ratios of each run.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
bench=0
[ "${1:-}" = "--bench" ] && bench=1
# The library build is niced so that it never starves other work on the machine. Its log is shown, then parsed
# (not through `tee /dev/stderr`, which would truncate a log file the caller redirected stderr to).
log=$(nice -n 19 "$root/scripts/build-openmp-kokkos.sh")
printf '%s\n' "$log"
prefix=$(printf '%s\n' "$log" | sed -n 's/^FRACAS_KOKKOS_OPENMP_PREFIX=//p' | tail -n 1)
[ -n "$prefix" ] || { echo "run-portability-tests: no Kokkos prefix from build-openmp-kokkos.sh" >&2; exit 1; }
build="$root/build-portability"
mkdir -p "$build"
cmake -S "$root/tests/portability" -B "$build" -DCMAKE_PREFIX_PATH="$prefix" > "$build/configure.log" 2>&1 ||
  { cat "$build/configure.log"; exit 1; }
make -C "$build" -j "${FRACAS_JOBS:-2}" --no-print-directory
ctest --test-dir "$build" --output-on-failure
[ "$bench" -eq 1 ] || exit 0
[ -x "$build/bench_kernel_backends" ] || { echo "run-portability-tests: Google Benchmark not found" >&2; exit 1; }
for threads in 1 2; do
  OMP_PROC_BIND=false "$build/bench_kernel_backends" --kokkos-threads=$threads --benchmark_format=json \
    > "$build/bench_threads$threads.json"
done
/usr/bin/python3 - "$build" <<'PY'
import json, sys
build = sys.argv[1]
for threads in (1, 2):
    rows = {b["name"]: b["items_per_second"] for b in json.load(open(f"{build}/bench_threads{threads}.json"))["benchmarks"]}
    for kernel in ("ElementForces", "InterfaceForces", "ContactPairs"):
        serial = rows[f"{kernel}<Kokkos::Serial>/real_time"]
        openmp = rows[f"{kernel}<Kokkos::OpenMP>/real_time"]
        print(f"{threads} thread(s)  {kernel:16s} Serial {serial / 1e6:7.2f} M/s  OpenMP {openmp / 1e6:7.2f} M/s  "
              f"OpenMP / Serial {openmp / serial:.2f}")
PY
