#!/usr/bin/env bash
# The repository stands alone: no tracked file refers to the development tree's shared folder (the seed paper,
# design notes, benchmark and validation references, PEPT data live there, outside a user's clone). Whatever
# a document or a test needs is copied into the repository. Usage: check_standalone.sh <source dir>
set -euo pipefail
cd "$1"
pattern='\.\./'"shared"'\b'
if ! git rev-parse --is-inside-work-tree >/dev/null 2>&1; then
  echo "not a git checkout: nothing to check"; exit 0
fi
found=$(git ls-files -z | xargs -0 grep -lIE "$pattern" -- 2>/dev/null || true)
if [ -n "$found" ]; then
  echo "these files refer to the shared folder beside the development tree, which a clone does not have:"
  echo "$found"
  exit 1
fi
test -f LICENSE || { echo "no LICENSE file"; exit 1; }
echo "ok: no tracked file refers to the shared folder; LICENSE present"
