#!/usr/bin/env bash
# Installs, builds and runs the whole test suite (C++ and pvpython/pvbatch/GUI tests) under one
# X server. Exits non-zero on any failure.
set -euo pipefail
cd "$(dirname "$0")"
./build.sh
cd build
xvfb-run -a -s "-screen 0 1280x1024x24" ctest --output-on-failure -j 2 "$@"
