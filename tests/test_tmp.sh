#!/usr/bin/env bash
# The temporary folder of the tests (TMPDIR of every ctest test, see tests/CMakeLists.txt).
#   test_tmp.sh reset DIR   empty it before the tests (ctest fixture setup)
#   test_tmp.sh check DIR   fail if the tests left anything in it (ctest fixture cleanup: runs after them all)
# DPM_KEEP_TEST_FILES=1 keeps the tests' folders on purpose: then leftovers are listed, not a failure.
set -euo pipefail
mode=$1
folder=$2
case $mode in
  reset)
    rm -rf "$folder"
    mkdir -p "$folder"
    ;;
  check)
    shopt -s nullglob dotglob
    left=("$folder"/*)
    if [ ${#left[@]} -eq 0 ]; then
      echo "no files left by the tests in $folder"
      exit 0
    fi
    echo "${#left[@]} entries left by the tests in $folder (every test must remove its temporary files):"
    printf '  %s\n' "${left[@]##*/}"
    if [ "${DPM_KEEP_TEST_FILES:-}" = 1 ]; then
      echo "(kept on purpose: DPM_KEEP_TEST_FILES=1)"
      exit 0
    fi
    exit 1
    ;;
  *)
    echo "usage: test_tmp.sh reset|check DIR" >&2
    exit 64
    ;;
esac
