#!/usr/bin/env bash
# Installs what dpmapp needs, builds it, and runs the settling demo end to end (about 15 s of stepping).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
bash scripts/build.sh
build/app/dpmapp run cases/settling.yaml --output demo_output --overwrite
echo "Open demo_output/particles.pvd and demo_output/walls.pvd in ParaView (Glyph filter, scale by 'radius')."
