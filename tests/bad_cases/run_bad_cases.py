#!/usr/bin/env python3
"""Runs `dpmapp check` on every deliberately bad case file in this folder and asserts its messages.

Each file states what must be reported, in comment lines at its top:
    # expect: settling_typo.yaml:12:5: error: unknown key 'stifness'      (YAML)
    <!-- expect: bad.xml:4:3: error: unknown key -->                       (XML)
Every `expect` text must appear in the output (stderr), the exit code must be 2 (invalid case), and the
check must finish within the timeout (no hang) without a crash (no signal, no sanitizer report).
Usage: run_bad_cases.py <path to dpmapp>
"""
import pathlib
import re
import subprocess
import sys

HERE = pathlib.Path(__file__).resolve().parent
EXPECT = re.compile(r"^\s*(?:#|<!--)\s*expect:\s*(.*?)\s*(?:-->)?\s*$")
INVALID_CASE = 2


def expectations(path):
    found = []
    for line in path.read_text(errors="replace").splitlines():
        m = EXPECT.match(line)
        if m:
            found.append(m.group(1))
    return found


def main():
    dpmapp = pathlib.Path(sys.argv[1]).resolve()
    cases = sorted(p for p in HERE.iterdir() if p.suffix in (".yaml", ".yml", ".xml"))
    failures = []
    for case in cases:
        wanted = expectations(case)
        if not wanted:
            failures.append(f"{case.name}: states no '# expect:' line")
            continue
        try:
            run = subprocess.run([str(dpmapp), "check", case.name], cwd=HERE, capture_output=True, text=True,
                                 timeout=30)
        except subprocess.TimeoutExpired:
            failures.append(f"{case.name}: dpmapp check hung (over 30 s)")
            continue
        output = run.stdout + run.stderr
        if run.returncode != INVALID_CASE:
            failures.append(f"{case.name}: exit code {run.returncode}, expected {INVALID_CASE}\n{output}")
        if "Sanitizer" in output or "runtime error" in output:
            failures.append(f"{case.name}: sanitizer report\n{output}")
        for text in wanted:
            if text not in output:
                failures.append(f"{case.name}: missing expected message:\n    {text}\n  got:\n{output}")
    print(f"{len(cases)} bad case files checked, {len(failures)} failures")
    for f in failures:
        print("FAIL", f)
    sys.exit(1 if failures or len(cases) < 20 else 0)


if __name__ == "__main__":
    main()
