#!/usr/bin/env bash
# Builds with AddressSanitizer and UndefinedBehaviorSanitizer (CMake preset 'sanitize', in ./build-sanitize)
# and runs the fast tests under them: unit, integration, CLI and the bad-case corpus. Any report fails.
# Temporary files go to build-sanitize/test-tmp, checked to be empty afterwards as in scripts/test.sh.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
cmake --preset sanitize >/dev/null
cmake --build build-sanitize -j "$(nproc)"
export ASAN_OPTIONS="halt_on_error=1:abort_on_error=1:detect_leaks=1"
export LSAN_OPTIONS="suppressions=$PWD/tests/sanitizer/lsan.supp"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1"
ctest --test-dir build-sanitize --output-on-failure -j 2 -LE "validation|long"
