#!/usr/bin/env bash
# Installs what is missing, builds, and runs the whole fast test suite: unit, integration, CLI, the bad-case
# corpus, schema validation of every case and the fast validation tier; then the same tests (without the
# validation tier) again under AddressSanitizer and UndefinedBehaviorSanitizer (skip with DPM_SANITIZE=0).
# Long validation runs and benchmarks are not part of it (validation/README.md).
# The tests' temporary files go to build/test-tmp; ctest fails (test_tmp_clean) if any test leaves one.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
bash scripts/build.sh
ctest --test-dir build --output-on-failure -j 2 -LE long
if [ "${DPM_SANITIZE:-1}" != 0 ]; then
  bash scripts/test-sanitizers.sh
fi
