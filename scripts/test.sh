#!/usr/bin/env bash
# Installs what is missing, builds, and runs the whole fast test suite (unit, CLI, bad-case corpus,
# schema validation of every case). Long validation runs and benchmarks are not part of it.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
bash scripts/build.sh
ctest --test-dir build --output-on-failure -j 2 -LE long
