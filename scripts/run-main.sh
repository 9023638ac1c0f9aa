#!/usr/bin/env bash
# The main job: set up, run the default scene, and plot it. Results and figure in results/elastic_pulse/.
# Usage: scripts/run-main.sh [ranks]   (default 2 MPI ranks)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/scripts/setup.sh"
ranks=${1:-2}
cd "$root"
mpirun --allow-run-as-root --oversubscribe -np "$ranks" build/app/fracas input/elastic_pulse.xml
/usr/bin/python3 scripts/plot_snapshots.py results/elastic_pulse
