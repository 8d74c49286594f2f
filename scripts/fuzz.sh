#!/usr/bin/env bash
# Fuzzes the readers with libFuzzer (clang, ASan + UBSan; docs/fuzzing.md).
#
#   bash scripts/fuzz.sh [target|all] [seconds]      default: every target in fuzz/targets.txt, 600 s each
#
# Installs clang if it is missing, configures and builds the CMake preset 'fuzz' (./build-fuzz), lays each
# target's seed corpus from the folders fuzz/targets.txt names, and runs the targets one after the other.
# Inputs found are kept in build-fuzz/corpus/<target>/ (so later runs go on from them), logs in
# build-fuzz/logs/<target>.log, and crashing, hanging or memory-hungry inputs in build-fuzz/artifacts/<target>/.
# Prints one summary line per target and exits non-zero if any target found a crash, a hang, a sanitizer
# report or a leak. Replay an artefact: build-fuzz/fuzz/<target> build-fuzz/artifacts/<target>/<file>
set -euo pipefail
cd "$(dirname "$0")/.."

want="${1:-all}"
seconds="${2:-600}"
if ! [[ "$seconds" =~ ^[0-9]+$ ]] || [ "$seconds" -eq 0 ]; then
  echo "usage: bash scripts/fuzz.sh [target|all] [seconds]" >&2
  exit 64
fi

# The targets: "<target> <seed folders> <dictionary> [<seed mode>]", comments and blank lines skipped.
mapfile -t lines < <(grep -v '^[[:space:]]*\(#\|$\)' fuzz/targets.txt)
selected=()
for line in "${lines[@]}"; do
  read -r name _ <<<"$line"
  if [ "$want" = all ] || [ "$want" = "$name" ]; then selected+=("$line"); fi
done
if [ ${#selected[@]} -eq 0 ]; then
  echo "unknown fuzz target '$want'; fuzz/targets.txt lists:" >&2
  for line in "${lines[@]}"; do read -r name _ <<<"$line"; echo "  $name" >&2; done
  exit 64
fi

# clang with libFuzzer's runtime (Debian's clang pulls in libclang-rt-<version>-dev), only for this script,
# so that the normal test command stays as light as it is.
bash scripts/install-deps.sh
if ! command -v clang++ >/dev/null || ! echo 'extern "C" int LLVMFuzzerTestOneInput(const char*, unsigned long) { return 0; }' \
    | clang++ -x c++ -fsanitize=fuzzer - -o /dev/null 2>/dev/null; then
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq clang
fi

targets=()
for line in "${selected[@]}"; do read -r name _ <<<"$line"; targets+=("$name"); done
cmake --preset fuzz >/dev/null
cmake --build build-fuzz -j "$(nproc)" --target "${targets[@]}"

export ASAN_OPTIONS="halt_on_error=1:abort_on_error=1:detect_leaks=1"
export LSAN_OPTIONS="suppressions=$PWD/tests/sanitizer/lsan.supp"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1"

# Copies the seed files into a fresh seed folder: with the format byte that fuzz_case_reader reads put first
# ('case' mode: .yaml/.yml behind 'y', .xml behind 'x', other files left out), or as they are ('raw' mode).
lay_seeds() {
  local folders="$1" mode="$2" out="$3" folder file prefix
  rm -rf "$out"
  mkdir -p "$out"
  IFS=',' read -r -a folder_list <<<"$folders"
  for folder in "${folder_list[@]}"; do
    [ -d "$folder" ] || { echo "fuzz/targets.txt: no seed folder '$folder'" >&2; exit 1; }
    for file in "$folder"/*; do
      [ -f "$file" ] || continue
      prefix=""
      if [ "$mode" = case ]; then
        case "$file" in
          *.yaml | *.yml) prefix=y ;;
          *.xml) prefix=x ;;
          *) continue ;;
        esac
      fi
      { printf '%s' "$prefix"; cat "$file"; } >"$out/$(echo "$folder" | tr / _)__$(basename "$file")"
    done
  done
}

failed=0
summaries=()
for line in "${selected[@]}"; do
  read -r name folders dict mode <<<"$line"
  mode="${mode:-case}"
  seeds="build-fuzz/seeds/$name"
  corpus="build-fuzz/corpus/$name"
  artifacts="build-fuzz/artifacts/$name"
  log="build-fuzz/logs/$name.log"
  mkdir -p "$corpus" "$artifacts" build-fuzz/logs
  if [ "$mode" = checkpoint ]; then
    # Real checkpoints of a small scene with every kind of state, written by this build (a run of 300 steps).
    cmake --build build-fuzz -j "$(nproc)" --target dpmapp >/dev/null
    build-fuzz/app/dpmapp run fuzz/checkpoint_seed.yaml -o build-fuzz/checkpoint_seed_run --overwrite >/dev/null
    mode=raw
  fi
  lay_seeds "$folders" "$mode" "$seeds"
  dict_flag=()
  if [ "$dict" != "-" ]; then dict_flag=("-dict=$dict"); fi
  stamp="$(mktemp)"
  echo "== $name: $seconds s, seeds $folders ($(ls "$seeds" | wc -l) files), log $log"
  status=0
  "build-fuzz/fuzz/$name" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 "${dict_flag[@]}" \
    -print_final_stats=1 -artifact_prefix="$artifacts/" "$corpus" "$seeds" >"$log" 2>&1 || status=$?

  # The figures libFuzzer printed: the last status line (#N DONE cov: ... ft: ... corp: ...) and the stats.
  last="$(grep -E '^#[0-9]+' "$log" | tail -n 1 || true)"
  stat() { sed -n "s/^stat::$1: *//p" "$log" | tail -n 1; }
  execs="$(stat number_of_executed_units)"
  rate="$(stat average_exec_per_sec)"
  cov="$(sed -n 's/.* cov: \([0-9]*\).*/\1/p' <<<"$last")"
  ft="$(sed -n 's/.* ft: \([0-9]*\).*/\1/p' <<<"$last")"
  corp="$(sed -n 's/.* corp: \([0-9]*\/[0-9a-zA-Z]*\).*/\1/p' <<<"$last")"
  mapfile -t new_artifacts < <(find "$artifacts" -type f -newer "$stamp" \( -name 'crash-*' -o -name 'timeout-*' \
    -o -name 'oom-*' -o -name 'leak-*' \))
  rm -f "$stamp"
  found=${#new_artifacts[@]}
  if [ "$status" -ne 0 ] && [ "$found" -eq 0 ]; then found=1; fi  # died without an artefact: still a failure
  summary="$name: ${execs:-?} execs in $seconds s (${rate:-?} exec/s), cov ${cov:-?}, ft ${ft:-?}, corpus ${corp:-?}, crashes $found"
  summaries+=("$summary")
  if [ "$found" -ne 0 ]; then
    failed=1
    echo "FAIL $summary (exit $status); the report:" >&2
    grep -E -A 30 '==[0-9]+==ERROR|runtime error|deadly signal|terminate called|ALARM|out-of-memory' "$log" | head -n 60 >&2 || true
    for a in "${new_artifacts[@]}"; do echo "artefact: $a (replay: build-fuzz/fuzz/$name $a)" >&2; done
  fi
done

echo
for s in "${summaries[@]}"; do echo "$s"; done
exit "$failed"
