#!/usr/bin/env python3
"""Mutation testing of the physics core (docs/mutation-testing.md); started by scripts/mutation-test.sh.

A rule-based mutator (written for this project) proposes one-token changes to the C++ sources of the physics
core; a seeded sample of them is applied one at a time *in place*, in the worktree, with the original saved
under <build>/restore/ first and put back after every mutant (and by the shell wrapper's trap on any exit).
Each mutant is built in a dedicated build folder (only the mutated object is recompiled, ccache for the
restores), then the fast suite runs fast-first and stops at the first failure:

  1. dpm_tests, the GoogleTest binary, restricted to its quick tests (--gtest_fail_fast);
  2. dpm_tests, the slower remainder;
  3. dpmapp is linked, then ctest -LE "long|unit" --stop-on-failure (the CLI tests and validation_fast).

Verdicts: killed (a test failed), timeout (a stage ran past its limit: an endless loop counts as killed),
survived (every stage passed), build-failed (the mutant does not compile; not counted in the kill rate).
Every result is appended to a JSON-lines log; `summary` prints the figures and the survivors.
"""
from __future__ import annotations

import argparse
import datetime as dt
import json
import os
import random
import re
import shutil
import signal
import subprocess
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent

# The physics core: contact laws, the pair and wall loops, the integrator, the time step, the walls.
DEFAULT_FILES = [
    "library/contact/contact_table.cpp",
    "library/contact/normal_slots.cpp",
    "library/contact/tangential_slots.cpp",
    "library/contact/resistance_slots.cpp",
    "library/engine/pair_forces.cpp",
    "library/engine/simulation.cpp",
    "library/engine/integration.cpp",
    "library/engine/time_step.cpp",
    "library/walls/wall.cpp",
    "library/walls/plane_wall.cpp",
    "library/walls/cylinder_wall.cpp",
    "library/walls/axisymmetric_wall.cpp",
    "library/walls/polygon_wall.cpp",
    "library/walls/triangle_wall.cpp",
    "library/walls/mesh_wall.cpp",
    "library/walls/intersection_wall.cpp",
]

# ---------------------------------------------------------------------------------------------------------
# The mutator. It works line by line on the code part of a line (string literals masked, comments cut off)
# and skips preprocessor lines and block comments. Binary operators are only recognised with a space on
# both sides (the project is clang-formatted), which keeps templates, pointers and references out.

SWAPS = [
    # arithmetic operator swaps
    ("aor", " + ", " - "), ("aor", " - ", " + "), ("aor", " * ", " / "), ("aor", " / ", " * "),
    ("aor", " += ", " -= "), ("aor", " -= ", " += "), ("aor", " *= ", " /= "), ("aor", " /= ", " *= "),
    # comparison flips: the boundary and the negation
    ("ror", " < ", " <= "), ("ror", " <= ", " < "), ("ror", " > ", " >= "), ("ror", " >= ", " > "),
    ("ror", " == ", " != "), ("ror", " != ", " == "),
    ("lcr", " && ", " || "), ("lcr", " || ", " && "),
    # swapped arguments of the commonest two-argument calls, and boolean constants
    ("swap", "std::min(", "std::max("), ("swap", "std::max(", "std::min("),
    ("const", "true", "false"), ("const", "false", "true"),
]

NUMBER = re.compile(r"(?<![\w.])(\d+\.\d*|\d*\.\d+|\d+)([eE][-+]?\d+)?(?![\w.])")
UNARY_MINUS = re.compile(r"(?<=[(=,\s])-(?=[A-Za-z_(])")
STATEMENT_START = re.compile(r"^\s*(?!return\b|const\b|auto\b|double\b|int\b|bool\b|std::|static\b|using\b|"
                             r"case\b|default\b|break\b|continue\b|throw\b|for\b|while\b|if\b|else\b)[A-Za-z_]")


def mask_strings(code: str) -> str:
    """The line with the inside of string and character literals replaced by '#'."""
    out, quote, escaped = [], None, False
    for ch in code:
        if quote:
            out.append(ch if ch == quote and not escaped else "#")
            if ch == quote and not escaped:
                quote = None
            escaped = ch == "\\" and not escaped
        else:
            out.append(ch)
            if ch in "\"'":
                quote, escaped = ch, False
    return "".join(out)


def code_part(line: str) -> str:
    masked = mask_strings(line)
    cut = masked.find("//")
    return masked if cut < 0 else masked[:cut]


def tweak_number(text: str) -> str:
    """A one-digit change of a literal: the last significant digit up by one (9 goes down to 8)."""
    digits = [i for i, ch in enumerate(text) if ch.isdigit()]
    mantissa_end = len(text)
    for mark in "eE":
        if mark in text:
            mantissa_end = text.index(mark)
    significant = [i for i in digits if i < mantissa_end]
    nonzero = [i for i in significant if text[i] != "0"] or significant
    i = nonzero[-1] if "." in text[:mantissa_end] or not nonzero else significant[-1]
    d = int(text[i])
    return text[:i] + str(d + 1 if d < 9 else 8) + text[i + 1:]


def line_mutants(line: str, previous_code: str):
    """Yield (operator, mutated line) for one source line."""
    code = code_part(line)
    stripped = code.strip()
    if not stripped or stripped.startswith("#") or '"' in line or "throw " in code:
        return  # preprocessor lines, and messages: a string on the line means text, not physics
    for op, old, new in SWAPS:
        start = 0
        while (k := code.find(old, start)) >= 0:
            start = k + 1
            if op == "const" and (code[k - 1:k].isalnum() or code[k + len(old):k + len(old) + 1].isalnum()):
                continue
            if op == "ror" and old.strip() in ("<", ">") and re.search(r"\b(template|static_cast|std::\w+)\s*<", code):
                continue
            yield op, line[:k] + new + line[k + len(old):]
    for m in NUMBER.finditer(code):
        if code[max(0, m.start() - 1):m.start()] in ("[",) or "[" in code[m.end():m.end() + 1]:
            continue  # array sizes and indices: the mutant mostly does not compile or reads out of bounds
        text = m.group(0)
        yield "const", line[:m.start()] + tweak_number(text) + line[m.end():]
    for m in UNARY_MINUS.finditer(code):
        yield "sign", line[:m.start()] + line[m.start() + 1:]
    # the negated right-hand side of an assignment of a single-line statement
    assign = re.search(r"(?<![=!<>+\-*/])=(?!=)\s*(.+);\s*$", code)
    if assign and "{" not in assign.group(1) and previous_code.rstrip()[-1:] in (";", "{", "}", ":", ""):
        rhs = assign.group(1)
        if not re.search(r"[,?]|nullptr|\bk[A-Z]", rhs):  # comma lists, conditionals, pointers, enumerators
            yield "sign", line[:assign.start(1)] + "-(" + rhs + ")" + line[assign.end(1):]
    # deleted statement: an assignment or a call on one line
    if (stripped.endswith(";") and STATEMENT_START.match(code) and "{" not in stripped and "}" not in stripped
            and previous_code.rstrip()[-1:] in (";", "{", "}", ":", "")
            and (re.search(r"\s[-+*/]?=\s", code) or "(" in stripped)):
        indent = line[:len(line) - len(line.lstrip())]
        yield "delete", indent + "/* statement deleted */;\n"


def file_mutants(rel: str):
    lines = (ROOT / rel).read_text().splitlines(keepends=True)
    in_block, previous_code, seen = False, "", set()
    for number, line in enumerate(lines, 1):
        code = code_part(line)
        if in_block:
            if "*/" in code:
                in_block = False
            continue
        if code.lstrip().startswith("/*"):
            in_block = "*/" not in code
            continue
        for op, mutated in line_mutants(line, previous_code):
            if mutated != line and (number, mutated) not in seen:
                seen.add((number, mutated))
                yield {"file": rel, "line": number, "operator": op, "original": line.rstrip("\n"),
                       "mutated": mutated.rstrip("\n")}
        if code.strip():
            previous_code = code


def sample(files, n, seed):
    """n mutants spread over the files in proportion to their candidates (at least one each), seeded."""
    rng = random.Random(seed)
    pools = {f: list(file_mutants(f)) for f in files}
    total = sum(len(p) for p in pools.values())
    if n >= total:
        quotas = {f: len(p) for f, p in pools.items()}
    else:
        quotas = {f: min(len(p), max(1, n * len(p) // total)) for f, p in pools.items()}
        rest = sorted(pools, key=lambda f: (n * len(pools[f]) / total) % 1, reverse=True)
        while sum(quotas.values()) < n:
            progressed = False
            for f in rest:
                if sum(quotas.values()) < n and quotas[f] < len(pools[f]):
                    quotas[f] += 1
                    progressed = True
            if not progressed:
                break
        while sum(quotas.values()) > n:
            f = max(quotas, key=lambda g: quotas[g])
            quotas[f] -= 1
    chosen = []
    for f in files:
        chosen += rng.sample(pools[f], quotas[f])
    rng.shuffle(chosen)
    for k, m in enumerate(chosen, 1):
        m["id"] = f"s{seed}-{k:03d}"
    return chosen, pools


def load_handwritten(path: Path):
    """Hand-written mutants: JSON lines {id, file, find, replace}; `find` must occur on exactly one line."""
    out = []
    for raw in path.read_text().splitlines():
        if not raw.strip() or raw.lstrip().startswith("//"):
            continue
        spec = json.loads(raw)
        lines = (ROOT / spec["file"]).read_text().splitlines()
        hits = [i for i, l in enumerate(lines) if spec["find"] in l]
        if len(hits) != 1:
            sys.exit(f"{path}: {spec['id']}: '{spec['find']}' found on {len(hits)} lines of {spec['file']}")
        line = lines[hits[0]]
        out.append({"id": spec["id"], "file": spec["file"], "line": hits[0] + 1, "operator": "planted",
                    "original": line, "mutated": line.replace(spec["find"], spec["replace"], 1)})
    return out

# ---------------------------------------------------------------------------------------------------------
# Applying a mutant with a guaranteed restore.


class Restorer:
    """Saves a source file under <build>/restore/ before it is mutated and puts it back afterwards."""

    def __init__(self, build: Path):
        self.dir = build / "restore"

    def restore_all(self):
        if not self.dir.exists():
            return
        for saved in sorted(self.dir.rglob("*")):
            if saved.is_file():
                target = ROOT / saved.relative_to(self.dir)
                shutil.copyfile(saved, target)  # a fresh mtime: ninja must rebuild the original object
                saved.unlink()
                print(f"restored {target.relative_to(ROOT)}", file=sys.stderr)
        shutil.rmtree(self.dir, ignore_errors=True)

    def apply(self, m):
        target = ROOT / m["file"]
        lines = target.read_text().splitlines(keepends=True)
        if lines[m["line"] - 1].rstrip("\n") != m["original"]:
            raise RuntimeError(f"{m['id']}: {m['file']}:{m['line']} no longer reads as the mutant expects")
        saved = self.dir / m["file"]
        saved.parent.mkdir(parents=True, exist_ok=True)
        shutil.copy2(target, saved)
        lines[m["line"] - 1] = m["mutated"] + "\n"
        target.write_text("".join(lines))


def run_stage(cmd, timeout, cwd, env):
    """(status, seconds, output): status 'ok', 'failed' or 'timeout'; the whole process group is killed."""
    start = time.monotonic()
    proc = subprocess.Popen(cmd, cwd=cwd, env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                            errors="replace", start_new_session=True)
    try:
        out, _ = proc.communicate(timeout=timeout)
        status = "ok" if proc.returncode == 0 else "failed"
    except subprocess.TimeoutExpired:
        os.killpg(proc.pid, signal.SIGKILL)
        out, _ = proc.communicate()
        status = "timeout"
    return status, time.monotonic() - start, out


def gtest_culprit(out: str) -> str:
    failed = re.findall(r"^\[  FAILED  \] (\S+)", out, re.M)
    if failed:
        return failed[0]
    running = re.findall(r"^\[ RUN      \] (\S+)", out, re.M)
    return running[-1] if running else "dpm_tests (crash)"


def ctest_culprit(out: str) -> str:
    m = re.search(r"Test\s+#\d+: (\S+) \.+\s*\*+\s*(Failed|Timeout|Exception|Not Run)", out) or \
        re.search(r"Test\s+#\d+: (\S+) \.+\s*(\S.*?Exception.*)", out)
    if m:
        return m.group(1)
    started = re.findall(r"Start\s+\d+: (\S+)", out)
    done = set(re.findall(r"Test\s+#\d+: (\S+)", out))
    running = [t for t in started if t not in done]
    return running[0] if running else "ctest"


class Runner:
    def __init__(self, args):
        self.build = args.build.resolve()
        self.jobs = args.jobs
        self.factor = args.timeout_factor
        self.tmp = self.build / "mutant-tmp"
        self.env = dict(os.environ, CCACHE_BASEDIR=os.environ.get("CCACHE_BASEDIR", "/work"),
                        TMPDIR=str(self.tmp))
        self.baseline_file = self.build / "mutation-baseline.json"

    def ninja(self, target, timeout):
        return run_stage(["cmake", "--build", str(self.build), "-j", str(self.jobs), "--target", target],
                         timeout, ROOT, self.env)

    def fresh_tmp(self):
        shutil.rmtree(self.tmp, ignore_errors=True)
        self.tmp.mkdir(parents=True)

    def gtest(self, filt, timeout):
        self.fresh_tmp()
        exe = self.build / "tests" / "dpm_tests"
        return run_stage([str(exe), "--gtest_fail_fast", f"--gtest_filter={filt}", "--gtest_brief=1"], timeout,
                         self.build / "tests", self.env)

    def ctest(self, timeout):
        self.fresh_tmp()
        return run_stage(["ctest", "--test-dir", str(self.build), "-j", str(self.jobs), "-LE", "long|unit",
                          "--stop-on-failure", "--output-on-failure"], timeout, ROOT, self.env)

    def baseline(self, force=False):
        if self.baseline_file.exists() and not force:
            b = json.loads(self.baseline_file.read_text())
            if b.get("head") == git_head():
                return b
        print("baseline: building and timing the unmutated suite", flush=True)
        for target in ("dpm_tests", "dpmapp"):
            status, _, out = self.ninja(target, 3600)
            if status != "ok":
                sys.exit(f"baseline build of {target} failed:\n{out[-3000:]}")
        self.fresh_tmp()
        report = self.build / "mutation-gtest.json"
        status, seconds, out = run_stage([str(self.build / "tests" / "dpm_tests"), f"--gtest_output=json:{report}",
                                          "--gtest_brief=1"], 3600, self.build / "tests", self.env)
        if status != "ok":
            sys.exit(f"baseline: dpm_tests fails without a mutant:\n{out[-3000:]}")
        times = {}
        for suite in json.loads(report.read_text())["testsuites"]:
            for test in suite["testsuite"]:
                times[f"{suite['name']}.{test['name']}"] = float(test["time"].rstrip("s"))
        slow = sorted(t for t, s in times.items() if s >= 0.3)
        quick_s = sum(s for t, s in times.items() if t not in slow)
        slow_s = sum(times[t] for t in slow)
        status, ctest_s, out = self.ctest(3600)
        if status != "ok":
            sys.exit(f"baseline: ctest fails without a mutant:\n{out[-3000:]}")
        b = {"head": git_head(), "slow_tests": slow, "quick_seconds": quick_s, "slow_seconds": slow_s,
             "gtest_seconds": seconds, "ctest_seconds": ctest_s}
        self.baseline_file.write_text(json.dumps(b, indent=1))
        print(f"baseline: dpm_tests {seconds:.1f} s ({len(slow)} slower tests {slow_s:.1f} s), "
              f"ctest cli+validation {ctest_s:.1f} s", flush=True)
        return b

    def limit(self, seconds):
        return max(30.0, self.factor * seconds)

    def run_one(self, m, b, restorer):
        start = time.monotonic()
        result = dict(m)
        try:
            restorer.apply(m)
            status, _, out = self.ninja("dpm_tests", 900)
            if status != "ok":
                result.update(verdict="build-failed", test="", stage="build")
                return result
            slow = ":".join(b["slow_tests"])
            stages = [("gtest-quick", lambda: self.gtest(f"-{slow}", self.limit(b["quick_seconds"])), gtest_culprit),
                      ("gtest-slow", lambda: self.gtest(slow, self.limit(b["slow_seconds"])), gtest_culprit),
                      ("ctest", None, ctest_culprit)]
            for name, stage, culprit in stages:
                if name == "ctest":
                    status, _, out = self.ninja("dpmapp", 900)
                    if status != "ok":
                        result.update(verdict="build-failed", test="dpmapp", stage="build")
                        return result
                    status, _, out = self.ctest(self.limit(b["ctest_seconds"]))
                else:
                    status, _, out = stage()
                if status != "ok":
                    result.update(verdict="killed" if status == "failed" else "timeout", test=culprit(out),
                                  stage=name)
                    return result
            result.update(verdict="survived", test="", stage="")
            return result
        finally:
            restorer.restore_all()
            result["seconds"] = round(time.monotonic() - start, 1)


def git_head():
    """The committed trees the suite's timing depends on (not scripts/ or docs/, whose commits keep it)."""
    trees = [f"HEAD:{d}" for d in ("library", "app", "tests", "validation", "cases")]
    return subprocess.run(["git", "-C", str(ROOT), "rev-parse", *trees], capture_output=True,
                          text=True).stdout.split()


def summarise(log: Path, campaign: str | None):
    rows = [json.loads(l) for l in log.read_text().splitlines() if l.strip()]
    if campaign:
        rows = [r for r in rows if r.get("campaign") == campaign]
    count = {v: sum(r["verdict"] == v for r in rows) for v in ("killed", "timeout", "survived", "build-failed")}
    compiled = count["killed"] + count["timeout"] + count["survived"]
    rate = (count["killed"] + count["timeout"]) / compiled if compiled else float("nan")
    seconds = sum(r["seconds"] for r in rows)
    print(f"mutants {len(rows)}: killed {count['killed']}, timeout {count['timeout']}, survived "
          f"{count['survived']}, build-failed {count['build-failed']}; kill rate (killed + timeout) / compiled = "
          f"{count['killed'] + count['timeout']}/{compiled} = {100 * rate:.1f} %; {seconds / 60:.1f} min of mutant runs")
    per_file = {}
    for r in rows:
        per_file.setdefault(r["file"], []).append(r["verdict"])
    for f, vs in sorted(per_file.items()):
        print(f"  {f}: {len(vs)} mutants, {vs.count('killed') + vs.count('timeout')} killed, "
              f"{vs.count('survived')} survived, {vs.count('build-failed')} build-failed")
    survivors = [r for r in rows if r["verdict"] == "survived"]
    if survivors:
        print("survivors:")
        for r in survivors:
            print(f"  {r['id']} {r['file']}:{r['line']} [{r['operator']}]\n    - {r['original'].strip()}\n"
                  f"    + {r['mutated'].strip()}")


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = parser.add_subparsers(dest="command", required=True)
    for name in ("list", "run", "summary"):
        p = sub.add_parser(name)
        p.add_argument("--build", type=Path, default=ROOT / "build-mutation")
        p.add_argument("--log", type=Path, default=None, help="JSON lines (default <build>/mutation-log.jsonl)")
        p.add_argument("--files", nargs="+", default=DEFAULT_FILES)
        p.add_argument("--seed", type=int, default=11)
        p.add_argument("-n", "--mutants", type=int, default=100)
        p.add_argument("--handwritten", type=Path, help="a JSON-lines file of hand-written mutants instead")
        p.add_argument("--only", nargs="*", help="run only these mutant ids (of the sample or the file)")
        p.add_argument("--skip", type=int, default=0, help="skip the first K mutants of the sample (resume)")
        p.add_argument("--campaign", default=None, help="a label stored with each result (default: date+seed)")
        p.add_argument("--jobs", type=int, default=2)
        p.add_argument("--timeout-factor", type=float, default=4.0,
                       help="a stage's limit is this many times its baseline time (at least 30 s)")
        p.add_argument("--rebaseline", action="store_true")
        p.add_argument("--max-minutes", type=float, default=None,
                       help="start no further mutant after this many minutes (resume later with --skip)")
    args = parser.parse_args()
    log = args.log or args.build / "mutation-log.jsonl"

    if args.command == "summary":
        summarise(log, args.campaign)
        return
    mutants = load_handwritten(args.handwritten) if args.handwritten else sample(args.files, args.mutants, args.seed)[0]
    if args.command == "list":
        if not args.handwritten:
            _, pools = sample(args.files, 0, args.seed)
            for f, p in pools.items():
                print(f"# {f}: {len(p)} candidate mutants", file=sys.stderr)
        for m in mutants:
            print(json.dumps(m))
        return
    if args.only:
        mutants = [m for m in mutants if m["id"] in args.only]
    mutants = mutants[args.skip:]
    campaign = args.campaign or f"{dt.date.today()}-" + ("planted" if args.handwritten else f"seed{args.seed}")
    runner = Runner(args)
    restorer = Restorer(runner.build)
    restorer.restore_all()  # a mutant left behind by a killed campaign
    signal.signal(signal.SIGTERM, lambda *_: sys.exit(143))
    b = runner.baseline(args.rebaseline)
    log.parent.mkdir(parents=True, exist_ok=True)
    started = time.monotonic()
    try:
        for k, m in enumerate(mutants, 1):
            if args.max_minutes is not None and time.monotonic() - started > 60 * args.max_minutes:
                print(f"--max-minutes reached after {k - 1} mutants: resume with --skip {args.skip + k - 1}")
                break
            r = runner.run_one(m, b, restorer)
            r["campaign"] = campaign
            with log.open("a") as out:
                out.write(json.dumps(r) + "\n")
            print(f"[{k}/{len(mutants)}] {r['id']} {r['file']}:{r['line']} {r['operator']}: {r['verdict']}"
                  f"{' by ' + r['test'] if r['test'] else ''} ({r['seconds']} s)", flush=True)
    finally:
        restorer.restore_all()
        # the restored sources are rebuilt so that the build folder matches the worktree again
        runner.ninja("dpm_tests", 900)
    summarise(log, campaign)


if __name__ == "__main__":
    main()
