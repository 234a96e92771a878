#!/usr/bin/env bash
# Installs what is missing, then configures and builds VesselMorph into build/.
set -euo pipefail
cd "$(dirname "$0")"
./install-dependencies.sh
if [ ! -f build/CMakeCache.txt ]; then
  cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
fi
cmake --build build -j "$(nproc)"
