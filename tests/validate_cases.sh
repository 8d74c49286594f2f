#!/usr/bin/env bash
# Validates every case file in cases/ twice: with `dpmapp check` (the application's own validation, which
# also builds the scene) and with check-jsonschema against schema/case.schema.json (an independent
# validator of the committed schema). XML cases are turned into JSON by `dpmapp convert` first.
set -euo pipefail
dpmapp=$1
root=$2
validator=$root/.venv/bin/check-jsonschema
command -v check-jsonschema >/dev/null && validator=$(command -v check-jsonschema)
[ -x "$validator" ] || { echo "check-jsonschema not found: run scripts/install-deps.sh"; exit 1; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
status=0
shopt -s nullglob
for case in "$root"/cases/*.yaml "$root"/cases/*.yml "$root"/cases/*.xml; do
  name=$(basename "$case")
  "$dpmapp" check "$case" || { echo "FAIL dpmapp check $name"; status=1; }
  target=$case
  if [[ $case == *.xml ]]; then
    target=$work/${name%.xml}.json
    "$dpmapp" convert "$case" > "$target"
  fi
  if "$validator" --schemafile "$root/schema/case.schema.json" "$target"; then
    echo "schema ok: $name"
  else
    echo "FAIL schema $name"
    status=1
  fi
done
exit $status
