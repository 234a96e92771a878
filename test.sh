#!/usr/bin/env bash
# Installs, builds and runs the whole test suite (C++ and pvpython/pvbatch/GUI tests) under one
# X server. Exits non-zero on any failure. -noreset: without it Xvfb resets whenever its last
# client leaves and refuses a client that connects meanwhile (ParaView probes the display, closes
# it and reconnects at once: about one render test in ten aborted with "bad X server connection").
set -euo pipefail
cd "$(dirname "$0")"
./build.sh
(cd build && xvfb-run -a -s "-screen 0 1280x1024x24 -noreset" ctest --output-on-failure -j 2 "$@")

# The plain C++ core and 0D solver again, under AddressSanitizer and UndefinedBehaviorSanitizer
# (clang), with short bounded libFuzzer runs of the JSON, .flow and centerline-graph readers.
if [ ! -f build-sanitize/CMakeCache.txt ]; then
  CC=clang CXX=clang++ cmake -S . -B build-sanitize -DVESSELMORPH_BUILD_PLUGIN=OFF -DVESSELMORPH_FUZZ=ON \
    -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DCMAKE_CXX_FLAGS="-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer"
fi
cmake --build build-sanitize -j "$(nproc)"
(cd build-sanitize && ctest --output-on-failure -j 2 "$@")
