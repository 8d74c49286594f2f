#!/usr/bin/env python3
"""Checks that the JSON Schema points at the right key for every YAML bad case in this folder.

schema_errors.txt says, per case, at which keys check-jsonschema must report an error, or why the schema
accepts the case (an error only `dpmapp check` can find) or cannot even read it (a YAML syntax error). This
runs check-jsonschema once on every case, as CI and editors would, and compares: the keys must be exactly
those listed, so an error reported at the enclosing component ("not valid under any of the given schemas")
or at a wrong key fails.
Usage: check_schema_errors.py <schema file>    (run with the .venv python, where check-jsonschema is installed)
"""
import json
import pathlib
import re
import subprocess
import sys

HERE = pathlib.Path(__file__).resolve().parent
TABLE = HERE / "schema_errors.txt"
# check-jsonschema names the object for these two; the key is in the message.
UNEXPECTED = re.compile(r"^Additional properties are not allowed \((.*) (?:was|were) unexpected\)$")
REQUIRED = re.compile(r"^'(.*)' is a required property$")


def read_table():
    rows, problems = {}, []
    for number, line in enumerate(TABLE.read_text().splitlines(), 1):
        if not line.strip() or line.startswith("#"):
            continue
        case, _, rest = line.partition(" ")
        rest = rest.strip()
        if case in rows:
            problems.append(f"{TABLE.name}:{number}: {case} is listed twice")
        elif not (HERE / case).is_file():
            problems.append(f"{TABLE.name}:{number}: no such case file {case}")
        elif rest.startswith(("valid:", "unparsable:")):
            kind, _, why = rest.partition(":")
            if not why.strip():
                problems.append(f"{TABLE.name}:{number}: {case} must say why it is {kind}")
            rows[case] = (kind, set())
        elif rest and all(p.startswith("$") for p in rest.split()):
            rows[case] = ("paths", set(rest.split()))
        else:
            problems.append(f"{TABLE.name}:{number}: expected JSON paths, 'valid: why' or 'unparsable: why'")
    return rows, problems


def child(path, key):
    return f"{path}.{key}"


def key_paths(error):
    """The keys an error names: its path, or for an unknown or a missing key, that key inside the object."""
    unexpected = UNEXPECTED.match(error["message"])
    if unexpected:
        return {child(error["path"], k) for k in re.findall(r"'([^']*)'", unexpected.group(1))}
    required = REQUIRED.match(error["message"])
    if required:
        return {child(error["path"], required.group(1))}
    return {error["path"]}


def main():
    schema = pathlib.Path(sys.argv[1]).resolve()
    rows, failures = read_table()
    cases = sorted(p.name for p in HERE.iterdir() if p.suffix in (".yaml", ".yml"))
    failures += [f"{case}: not in {TABLE.name}" for case in cases if case not in rows]
    run = subprocess.run([sys.executable, "-m", "check_jsonschema", "--schemafile", str(schema),
                          "--output-format", "json", *cases], cwd=HERE, capture_output=True, text=True, timeout=300)
    try:
        report = json.loads(run.stdout)
    except json.JSONDecodeError:
        sys.exit(f"check-jsonschema gave no JSON report (exit code {run.returncode}):\n{run.stdout}\n{run.stderr}")
    found = {case: set() for case in cases}
    messages = {case: [] for case in cases}
    for error in report["errors"]:
        found[error["filename"]] |= key_paths(error)
        messages[error["filename"]].append(f"{error['path']}: {error['message'][:200]}")
    unparsable = {e["filename"] for e in report["parse_errors"]}

    for case in cases:
        if case not in rows:
            continue
        kind, wanted = rows[case]
        got = "\n    ".join(messages[case]) or "(no schema error)"
        if kind == "unparsable":
            if case not in unparsable:
                failures.append(f"{case}: listed as unparsable, but check-jsonschema read it:\n    {got}")
        elif case in unparsable:
            failures.append(f"{case}: check-jsonschema could not parse it")
        elif kind == "valid":
            if found[case]:
                failures.append(f"{case}: listed as valid for the schema, but it reports (list the keys instead):\n"
                                f"    {got}")
        elif found[case] != wanted:
            failures.append(f"{case}: errors at {sorted(found[case])}, expected exactly {sorted(wanted)}:\n    {got}")

    checked = sum(1 for c in cases if rows.get(c, ("",))[0] == "paths")
    print(f"{len(cases)} YAML bad cases, {checked} with schema errors checked against {schema.name}, "
          f"{len(failures)} failures")
    for f in failures:
        print("FAIL", f)
    sys.exit(1 if failures or checked < 20 else 0)


if __name__ == "__main__":
    main()
