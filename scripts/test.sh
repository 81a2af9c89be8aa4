#!/usr/bin/env bash
# The test command: set-up, build, then the default suite (labels unit, verification and
# integration; the long studies, label study, run with `cd build && ctest -L study`).
# Usage: scripts/test.sh [extra ctest args, e.g. -L unit]
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/build.sh
cd build
ctest --output-on-failure --parallel "$(nproc)" --timeout 300 --label-exclude study "$@"
