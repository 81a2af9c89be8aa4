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
# Runs of the FEM solid also get pressure, growth and crack-path plots.
if grep -q '^\[solid.mesh\]' "$scene"; then
  /usr/bin/python3 scripts/plot_results.py "$output"
fi
echo "hydrofrac: result file $output; for ParaView: ${output%.h5}.xdmf (crack faces), and where the"
echo "           solvers wrote fields, ${output%.h5}.solid.xdmf (mesh, displacement, stress, interface elements)"
echo "           and ${output%.h5}.fluid.xdmf (lattice pressure, velocity, solid fraction)"
