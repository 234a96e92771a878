#!/usr/bin/env bash
# Installs, builds and runs the VesselMorph demo on a built-in idealized vessel; the results
# (surfaces, centerlines, rendered images) go to demo-output/.
set -euo pipefail
cd "$(dirname "$0")"
./build.sh
export PV_PLUGIN_PATH="$PWD/build/lib/paraview-5.11/plugins/VesselMorph"
rm -rf demo-output && mkdir -p demo-output  # no stale files from an earlier run
VESSELMORPH_DEMO_OUTPUT="$PWD/demo-output" \
  xvfb-run -a -s "-screen 0 1280x1024x24 -noreset" pvpython --force-offscreen-rendering Examples/demo.py
echo "Demo outputs in $PWD/demo-output:"
ls -1 demo-output
