#!/usr/bin/env bash
# The main command: set-up, build, run a scene (default: the reference coupled problem) with
# all its processes, and plot its history. Usage: scripts/run.sh [scene.toml] [coupler options]
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/build.sh
scene="${1:-configs/reference_slot.toml}"
shift || true
name="$(basename "$scene" .toml)"
output="results/${name}.h5"
build/bin/hydrofrac-coupler "$scene" --output "$output" "$@"
/usr/bin/python3 scripts/plot_history.py "$output"
