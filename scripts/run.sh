#!/usr/bin/env bash
# The main command: set-up, build, run a scene (default: a small KGD with all three processes,
# about 1.5 minutes on 2 cores) and plot it. Usage: scripts/run.sh [scene.toml] [coupler options]
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/build.sh
scene="${1:-configs/kgd_small.toml}"
shift || true
name="$(basename "$scene" .toml)"
output="results/${name}.h5"
build/bin/hydrofrac-coupler "$scene" --output "$output" "$@"
/usr/bin/python3 scripts/plot_history.py "$output"
# Coupled runs (a solid and a fluid) also get pressure, growth and crack-path plots.
if grep -q '^\[solid\]' "$scene" && grep -q '^\[fluid\]' "$scene"; then
  /usr/bin/python3 scripts/plot_results.py "$output"
fi
echo "hydrofrac: result file $output, ParaView file ${output%.h5}.xdmf (crack faces over time)"
