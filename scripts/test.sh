#!/usr/bin/env bash
# The test command: set-up, build, then the default suite (labels unit and integration).
# Usage: scripts/test.sh [extra ctest args, e.g. -L unit]
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/build.sh
cd build
ctest --output-on-failure --parallel "$(nproc)" --timeout 300 "$@"
