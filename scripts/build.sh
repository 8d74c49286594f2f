#!/usr/bin/env bash
# Configures and builds dpmapp (Release by default) into ./build.
set -euo pipefail
cd "$(dirname "$0")/.."
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE="${DPM_BUILD_TYPE:-Release}" >/dev/null
cmake --build build -j "$(nproc)"
