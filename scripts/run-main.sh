#!/usr/bin/env bash
# The main job: set up, run the quick sub-Rayleigh planar rupture (S = 1.0, no damage) and plot it.
# Results and figures in results/planar_s1.0_quick/.   Usage: scripts/run-main.sh [ranks]   (default 2)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/scripts/setup.sh"
ranks=${1:-2}
cd "$root"
mpirun --allow-run-as-root --oversubscribe -np "$ranks" build/app/fracas input/planar_s1.0_quick.xml
/usr/bin/python3 scripts/plot_snapshots.py results/planar_s1.0_quick
/usr/bin/python3 scripts/plot_rupture.py results/planar_s1.0_quick
