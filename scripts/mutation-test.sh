#!/usr/bin/env bash
# Mutation testing of the physics core (docs/mutation-testing.md). Not part of CI: a campaign takes hours.
#
#   scripts/mutation-test.sh                       # 100 sampled mutants, seed 11 (the defaults)
#   scripts/mutation-test.sh -n 30 --seed 5        # another sample
#   scripts/mutation-test.sh --handwritten scripts/mutants/planted.jsonl   # the planted bugs of issue 11
#   scripts/mutation-test.sh list -n 100           # print the sample without running it
#   scripts/mutation-test.sh summary               # figures and survivors of the log
#
# Mutants are applied in place in this worktree, one at a time, and built in build-mutation/ (configured
# here on first use, Release + ccache). The original of a mutated file is saved under
# build-mutation/restore/ first; it is put back after each mutant, and this script's trap puts back anything
# left there on every exit (also Ctrl-C or a kill of the Python helper), so no mutant stays in the sources.
# Do not edit or commit the mutated files while a campaign runs.
set -euo pipefail
cd "$(dirname "$0")/.."
root=$(pwd)
build=${DPM_MUTATION_BUILD:-$root/build-mutation}
export CCACHE_BASEDIR=${CCACHE_BASEDIR:-$(dirname "$root")}

restore() {
  if [ -d "$build/restore" ]; then
    (cd "$build/restore" && find . -type f -print0) | while IFS= read -r -d '' f; do
      cat "$build/restore/$f" > "$root/$f" && rm "$build/restore/$f" && echo "mutation-test.sh: restored ${f#./}" >&2
    done
    rm -rf "$build/restore"
  fi
}
trap restore EXIT INT TERM
restore

command=run
case "${1:-}" in list | run | summary) command=$1; shift ;; esac

if [ "$command" = run ] && [ ! -f "$build/build.ninja" ]; then
  launcher=()
  command -v ccache > /dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache)
  cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release "${launcher[@]}"
fi

python=python3
[ -x "$root/.venv/bin/python" ] && python="$root/.venv/bin/python"
"$python" "$root/scripts/mutation_test.py" "$command" --build "$build" "$@"
