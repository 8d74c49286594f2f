#!/usr/bin/env bash
# Every figure of bench/README.md in one command: the benchmark table (with the general-kernel and sorting
# twins), the profile, and (with --flags) the compiler-flag study, which builds three variants of dpmapp in
# build-flags/ first (about 15 minutes of building on 2 cores).
#
#   bash bench/reproduce.sh [--flags] [build/app/dpmapp]
set -euo pipefail
cd "$(dirname "$0")/.."
flags=0
if [[ "${1:-}" == "--flags" ]]; then flags=1; shift; fi
dpmapp="${1:-build/app/dpmapp}"
py=.venv/bin/python

echo "== benchmarks (best of 3; appended to bench/results.log)"
"$py" bench/run_bench.py "$dpmapp" --repeat 3
echo "== where the time goes"
"$py" bench/profile.py "$dpmapp" bench/cases/b1_n20.yaml bench/cases/b1_n40.yaml bench/cases/b2_n13.yaml

if (( flags )); then
  for variant in native lto noerrno; do
    case "$variant" in
      native) extra=(-DCMAKE_CXX_FLAGS=-march=native) ;;
      lto) extra=(-DCMAKE_INTERPROCEDURAL_OPTIMIZATION=ON) ;;
      noerrno) extra=(-DCMAKE_CXX_FLAGS=-fno-math-errno) ;;
    esac
    cmake -S . -B "build-flags/$variant" -G Ninja -DCMAKE_BUILD_TYPE=Release -DDPM_BUILD_TESTS=OFF "${extra[@]}" >/dev/null
    cmake --build "build-flags/$variant" --target dpmapp >/dev/null
    echo "== compiler flags: $variant (A) against the default build (B)"
    "$py" bench/run_bench.py "build-flags/$variant/app/dpmapp" --compare "$dpmapp" --only b1_n20 b1_n40 b2_n13 --repeat 3
  done
fi
