#!/usr/bin/env bash
# Fuzzes the decoder (envelope, verifier, semantic validation), the scene parser, the
# rasteriser's wall-mesh input and the restart-file reader with libFuzzer under ASan + UBSan (docs/reliability.md).
# Usage: scripts/fuzz.sh [seconds per harness, default 60]
# Installs clang, its runtime and libomp with apt-get, builds into build-fuzz/ (clang), and
# keeps the corpora in build-fuzz/corpus/<harness>; a crashing input lands in
# build-fuzz/crashes/<harness>/ (and must become a unit test).
set -euo pipefail
cd "$(dirname "$0")/.."
seconds="${1:-60}"
scripts/setup.sh
missing=()
for p in clang libclang-rt-14-dev libomp-dev; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  SUDO=""; [ "$(id -u)" -ne 0 ] && SUDO="sudo"
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi
generator=(); command -v ninja >/dev/null && generator=(-G Ninja)
[ -f build-fuzz/CMakeCache.txt ] || CC=clang CXX=clang++ cmake -S . -B build-fuzz "${generator[@]}" \
  -DCMAKE_BUILD_TYPE=RelWithDebInfo -DHYDROFRAC_FUZZ=ON -DHYDROFRAC_BUILD_TESTS=OFF -DHYDROFRAC_BUILD_BENCH=OFF \
  -DHYDROFRAC_NATIVE=OFF >/dev/null
cmake --build build-fuzz --parallel "$(nproc)" --target hydrofrac-fuzz-decode hydrofrac-fuzz-scene \
  hydrofrac-fuzz-rasterizer hydrofrac-fuzz-state hydrofrac-fuzz-seeds
mkdir -p build-fuzz/corpus/{decode,scene,rasterizer,state}
build-fuzz/bin/hydrofrac-fuzz-seeds build-fuzz/corpus/decode build-fuzz/corpus/state
cp configs/*.toml build-fuzz/corpus/scene/
status=0
for h in decode scene rasterizer state; do
  mkdir -p "build-fuzz/crashes/$h"
  echo "== $h: ${seconds} s"
  # -rss_limit_mb: a scene that asks for a huge allocation is a finding, not a machine swap.
  if ! build-fuzz/bin/hydrofrac-fuzz-$h "build-fuzz/corpus/$h" -max_total_time="$seconds" -print_final_stats=1 \
      -rss_limit_mb=4096 -artifact_prefix="build-fuzz/crashes/$h/" 2> "build-fuzz/$h.log"; then
    status=1
    echo "   FAILED: see build-fuzz/$h.log and build-fuzz/crashes/$h/"
  fi
  grep -E "stat::number_of_executed_units|stat::peak_rss_mb" "build-fuzz/$h.log" | sed 's/^/   /'
done
exit $status
