#!/usr/bin/env python3
"""Runs the benchmark cases of bench/BENCH.md (bench/cases/) and prints, per case: particles,
steps, wall time of the stepping, particle-steps per second, peak memory and the run's bytes per particle,
and the kinetic energy at the first and the last step. Each case is run --repeat times and the minimum wall
time is reported (the machine is shared). Every result is appended to bench/results.log with the date and the
git revision, so versions can be compared side by side.

    .venv/bin/python bench/run_bench.py build/app/dpmapp              # all cases, 3 repeats
    .venv/bin/python bench/run_bench.py build/app/dpmapp --only b1_n20 b2_n13 --repeat 5
    .venv/bin/python bench/run_bench.py build/app/dpmapp --compare other/build/app/dpmapp   # two builds, interleaved
"""
import argparse
import csv
import datetime
import json
import pathlib
import shutil
import subprocess
import sys
import tempfile

HERE = pathlib.Path(__file__).resolve().parent
ROOT = HERE.parent
# LIGGGHTS 3.8, 1 rank, BENCH.md (this machine's kind, December 2026); targets of issue 5 are 1.5x these.
LIGGGHTS = {"b1_n20": 3.1e7, "b1_n40": 2.5e7, "b2_n13": 1.6e7, "b2_n25": 1.2e7}
# Twins: the same case with one setting changed, and what their line says.
TWINS = {"_general": "the general contact kernel costs (issue 5: at most +5%)",
         "_unsorted": "without sorting by cell the stepping costs"}
KE_RATIO = {"b1_n20": 0.171, "b1_n40": 0.171, "b2_n13": 0.0091, "b2_n25": 0.0092}


def git_revision():
    r = subprocess.run(["git", "rev-parse", "--short=12", "HEAD"], cwd=ROOT, capture_output=True, text=True)
    dirty = subprocess.run(["git", "status", "--porcelain", "--untracked-files=no"], cwd=ROOT, capture_output=True,
                           text=True).stdout.strip()
    return (r.stdout.strip() or "unknown") + ("+changes" if dirty else "")


def run_once(dpmapp, case, workdir):
    folder = workdir / case.stem
    shutil.rmtree(folder, ignore_errors=True)
    r = subprocess.run([str(dpmapp), "run", str(case), "-o", str(folder)], capture_output=True, text=True)
    if r.returncode != 0:
        sys.exit(f"{case.name} failed:\n{r.stdout}\n{r.stderr}")
    summary = json.loads((folder / "summary.json").read_text())
    # Header cells are 'name [unit]' (docs/output-layout.md, "CSV"): keyed here by the name alone.
    rows = [{k.split(" [", 1)[0]: v for k, v in row.items()} for row in csv.DictReader((folder / "energy.csv").open())]
    ke = lambda row: float(row["translational_energy"])
    return {
        "particles": summary["particles"]["now"],
        "steps": summary["cost"]["steps_timed"],
        "wall": summary["cost"]["wall_seconds"],
        "peak_mb": summary["cost"]["peak_memory_bytes"] / 2**20,
        "bytes_per_particle": summary["cost"]["run_memory_bytes_per_particle"],
        "ke_first": ke(rows[0]),
        "ke_last": ke(rows[-1]),
        "ke_total_last": ke(rows[-1]) + float(rows[-1]["rotational_energy"]),
    }


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("dpmapp", type=pathlib.Path)
    ap.add_argument("--compare", type=pathlib.Path, help="a second dpmapp, run interleaved with the first")
    ap.add_argument("--only", nargs="+", help="case names (file stems), default: all")
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--log", type=pathlib.Path, default=HERE / "results.log")
    args = ap.parse_args()
    cases = sorted((HERE / "cases").glob("*.yaml"))
    if args.only:
        cases = [c for c in cases if c.stem in args.only]
    builds = [args.dpmapp.resolve()] + ([args.compare.resolve()] if args.compare else [])
    revision, now = git_revision(), datetime.datetime.now().isoformat(timespec="seconds")
    header = (f"{'case':24} {'build':6} {'N':>6} {'steps':>6} {'wall s':>7} {'p-steps/s':>9} {'vs LIGGGHTS':>11} "
              f"{'peak MB':>7} {'B/part':>6} {'KE0 J':>10} {'KE1/KE0':>8} {'ref':>6}")
    print(header)
    # A case's twins with one engine setting changed (b1_n20_general: the general contact kernel;
    # s1_random_order_unsorted: no sorting by cell) run interleaved with it, under the same machine noise.
    twins = {c.stem: c for c in cases if c.stem.endswith(tuple(TWINS))}
    with tempfile.TemporaryDirectory(prefix="dpm_bench_") as tmp, args.log.open("a") as log:
        for case in (c for c in cases if not c.stem.endswith(tuple(TWINS))):
            variants = [(name, dpmapp, case) for name, dpmapp in zip("AB", builds)]
            twin_suffix = next((t for t in TWINS if case.stem + t in twins), None)
            twin = twins.pop(case.stem + twin_suffix) if twin_suffix else None
            if twin:
                variants.append(("A", builds[0], twin))
            best = {}
            for _ in range(args.repeat):
                for v, (_, dpmapp, c) in enumerate(variants):  # interleaved, so that noise hits all alike
                    r = run_once(dpmapp, c, pathlib.Path(tmp))
                    if v not in best or r["wall"] < best[v]["wall"]:
                        best[v] = r
            for v, (name, dpmapp, c) in enumerate(variants):
                r = best[v]
                rate = r["particles"] * r["steps"] / r["wall"]
                base = next((c.stem.removesuffix(t) for t in TWINS if c.stem.endswith(t)), c.stem)  # same physics
                vs = f"{rate / LIGGGHTS[base]:.2f}x" if base in LIGGGHTS else "-"
                ratio = r["ke_last"] / r["ke_first"]
                ref = f"{KE_RATIO[base]:.4g}" if base in KE_RATIO else "-"
                print(f"{c.stem:24} {name:6} {r['particles']:6d} {r['steps']:6d} {r['wall']:7.2f} {rate:9.3g} {vs:>11} "
                      f"{r['peak_mb']:7.1f} {r['bytes_per_particle']:6.0f} {r['ke_first']:10.4g} {ratio:8.4f} {ref:>6}",
                      flush=True)
                log.write(json.dumps({"date": now, "git": revision, "build": str(dpmapp), "case": c.stem,
                                      "repeat": args.repeat, "particle_steps_per_second": rate, **r}) + "\n")
            if twin:
                extra = best[len(variants) - 1]["wall"] / best[0]["wall"] - 1
                same = best[len(variants) - 1]["ke_last"] == best[0]["ke_last"]
                print(f"{'':24} {TWINS[twin_suffix]} {100 * extra:+.1f}% against {case.stem}; final KE "
                      f"{'identical' if same else 'differs (round-off: another summation order)'}", flush=True)
        for twin in twins.values():  # asked for without its own case
            print(f"{twin.stem}: run it together with the case it is a twin of", file=sys.stderr)


if __name__ == "__main__":
    main()
