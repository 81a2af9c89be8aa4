#!/usr/bin/env bash
# The study command (not part of the test command): set-up, build, then
#   scripts/study.py            -> docs/error-vs-runtime.md, docs/figures/error_vs_runtime.png
#   scripts/stability_matrix.py -> docs/stability.md
# About 10 minutes on 2 cores. Runs go to build/study/ and build/stability/.
# Usage: scripts/study.sh [--ladder-only | --stability-only]
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/build.sh
status=0
if [[ "${1:-}" != "--stability-only" ]]; then
  /usr/bin/python3 scripts/study.py
fi
if [[ "${1:-}" != "--ladder-only" ]]; then
  # Exit status 1 when a case fails that should not; the doc is written either way.
  /usr/bin/python3 scripts/stability_matrix.py || status=$?
fi
exit "$status"
