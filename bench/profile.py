#!/usr/bin/env python3
"""Where the time of a benchmark case goes: runs the case under `perf record` (whole run, setup included) and
sums the samples of each function into the parts of a DEM step.

    .venv/bin/python bench/profile.py build/app/dpmapp bench/cases/b1_n20.yaml bench/cases/b2_n13.yaml

Needs `perf` (Debian package linux-perf) and permission to sample (as root, or kernel.perf_event_paranoid <= 1).
"""
import argparse
import pathlib
import re
import subprocess
import sys
import tempfile

# First match wins; a function not listed counts as "rest".
PARTS = [
    ("contact forces (pair loop and kernel)", r"pairForces|computeContact|springSlider|rotateIntoTangentPlane"),
    ("force reset (gravity, zero torques)", r"resetForces|memset"),
    ("time integration (half kick + drift + finite watch + skin test; second half kick)", r"halfKickAndDrift|dpm::kick\b"),
    ("periodic ghosts (moving the images with their particles; making them)", r"updateGhosts|makeGhosts|addImage"),
    ("neighbour search (cells, pair list, carried-over history, sort by cell)",
     r"listPairs|LinkedCells|HierarchicalGrid|touchingPairs|cellOrder|permuteOwned|sortByCell|_Hashtable|unordered_map"),
    ("walls", r"wallForces|Wall"),
    ("setup (reading the case, inserting particles)", r"RandomBox|Lattice|insert|YAML|yaml|loadCase|buildRun"),
]


def profile(dpmapp, case):
    with tempfile.TemporaryDirectory(prefix="dpm_profile_") as tmp:
        data = pathlib.Path(tmp) / "perf.data"
        subprocess.run(["perf", "record", "-q", "-o", str(data), str(dpmapp), "run", str(case), "-o",
                        str(pathlib.Path(tmp) / "run")], check=True, capture_output=True)
        report = subprocess.run(["perf", "report", "-i", str(data), "--no-children", "--sort", "symbol", "--stdio"],
                                check=True, capture_output=True, text=True).stdout
    shares = {name: 0.0 for name, _ in PARTS}
    shares["rest"] = 0.0
    top, rest = [], []
    for line in report.splitlines():
        m = re.match(r"\s*([\d.]+)%\s+\[[.k]\]\s+(.*?)\s*$", line)
        if not m:
            continue
        share, symbol = float(m.group(1)), m.group(2)
        top.append((share, symbol))
        part = next((name for name, pattern in PARTS if re.search(pattern, symbol)), "rest")
        shares[part] += share
        if part == "rest":
            rest.append((share, symbol))
    return shares, top[:8], rest[:4]


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("dpmapp", type=pathlib.Path)
    ap.add_argument("cases", type=pathlib.Path, nargs="+")
    args = ap.parse_args()
    for case in args.cases:
        shares, top, rest = profile(args.dpmapp.resolve(), case)
        print(f"## {case.stem}")
        for name, share in shares.items():
            print(f"{share:6.1f}%  {name}")
        print("top functions:")
        for share, symbol in top:
            print(f"{share:6.1f}%    {symbol[:110]}")
        print("largest in rest:")
        for share, symbol in rest:
            print(f"{share:6.1f}%    {symbol[:110]}")
        print(flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
