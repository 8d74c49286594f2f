#!/usr/bin/env python3
"""Runs a command and passes only if it exits with status 0 AND its standard output matches a regular
expression. (ctest's PASS_REGULAR_EXPRESSION alone ignores the exit code: a run that prints the expected
line and then crashes, or exits 1, would pass.)

Usage: expect_output.py REGEX COMMAND [ARG...]
"""
import re
import subprocess
import sys


def main():
    if len(sys.argv) < 3:
        print(__doc__, file=sys.stderr)
        return 64
    pattern, command = sys.argv[1], sys.argv[2:]
    run = subprocess.run(command, capture_output=True, text=True)
    sys.stdout.write(run.stdout)
    sys.stderr.write(run.stderr)
    failed = False
    if run.returncode != 0:
        print(f"expect_output: exit status {run.returncode}, expected 0", file=sys.stderr)
        failed = True
    if not re.search(pattern, run.stdout):
        print(f"expect_output: standard output does not match {pattern!r}", file=sys.stderr)
        failed = True
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
