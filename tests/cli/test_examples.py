#!/usr/bin/env python3
"""The example scenes of cases/ (README, 'Cases') at reduced length: each runs `--steps N` and must stop
cleanly at step N with every particle it inserted still in the domain (none removed, none left through a
closed face), a finite energy account and beads that moved. Their full runs take about a minute each and
are documented in the README with their cost; this catches a case that no longer builds, leaks at the start,
or goes unstable in its first steps.

The expected particle count is worked out here from the case's insertion blocks (lattice sites, random_box
counts), not taken from dpmapp, so a lattice that loses or doubles sites fails too.
Usage: test_examples.py <path to dpmapp> <source dir>"""
import json
import math
import pathlib
import shutil
import subprocess
import sys
import tempfile

DPMAPP = pathlib.Path(sys.argv[1]).resolve()
ROOT = pathlib.Path(sys.argv[2]).resolve()
# The examples and their step counts: enough steps for the lattices to start falling and touching (a few
# hundred neighbour-list rebuilds' worth of motion is not needed: the first contacts are what goes wrong).
EXAMPLES = {"drum.yaml": 400, "drum_lifters.yaml": 400, "hopper.yaml": 400, "chute.yaml": 400,
            "shear_cell.yaml": 400, "silo.yaml": 400, "fingering.yaml": 400}
UNITS = {"m": 1.0, "mm": 1e-3}


def length(value):
    if isinstance(value, (int, float)):
        return float(value)
    number, unit = value.split()
    return float(number) * UNITS[unit]


def expected_particles(case):
    total = 0
    for block in case["particles"]:
        if block["type"] == "lattice":
            cell = length(block["spacing"]) * (math.sqrt(2) if block.get("arrangement") == "fcc" else 1)
            lo, hi = block["region"]["min"], block["region"]["max"]
            # Whole cells only (library/insertion/inserters.cpp); the small tolerance as in a region that is an
            # exact multiple of the cell in decimal but not in binary.
            cells = [math.floor((length(h) - length(l)) / cell + 1e-9) for l, h in zip(lo, hi)]
            total += (4 if block.get("arrangement") == "fcc" else 1) * cells[0] * cells[1] * cells[2]
        elif block["type"] == "random_box":
            total += block["count"]
        elif block["type"] == "particle":
            total += 1
        elif block["type"] == "rough_base" and block.get("arrangement", "random") == "random":
            # Random sequential placement: coverage x area / (pi r^2) particles (rough_base.cpp), for a
            # constant radius on a plane normal to an axis, whose bed lies inside the domain over its whole
            # cross-section (the area is then the domain's, measured from draws that all fall inside).
            normal = block["surface"]["normal"]
            axis = [abs(c) for c in normal].index(1)
            lo, hi = case["simulation"]["domain"]["min"], case["simulation"]["domain"]["max"]
            area = math.prod(length(hi[a]) - length(lo[a]) for a in range(3) if a != axis)
            r = length(block["radius"])
            total += round(block.get("coverage", 0.5) * area / (math.pi * r * r))
        else:
            raise SystemExit(f"test_examples.py: no expected count for insertion '{block['type']}'")
    return total


def main():
    failures = []
    work = pathlib.Path(tempfile.mkdtemp(prefix="examples-"))
    try:
        for name, steps in EXAMPLES.items():
            path = ROOT / "cases" / name
            case = json.loads(subprocess.run([str(DPMAPP), "convert", str(path)], check=True, capture_output=True,
                                             text=True).stdout)
            out = work / name.removesuffix(".yaml")
            done = subprocess.run([str(DPMAPP), "run", str(path), "-o", str(out), "--steps", str(steps)],
                                  capture_output=True, text=True, timeout=120)
            problems = []
            if done.returncode != 0:
                problems.append(f"exit code {done.returncode}: {done.stderr.strip()[-500:]}")
            else:
                summary = json.loads((out / "summary.json").read_text())
                p, energy = summary["particles"], summary["energy_J"]
                want = expected_particles(case)
                checks = [
                    (summary["status"] == "stopped", f"status {summary['status']!r}, not 'stopped'"),
                    (summary["time"]["steps"] == steps, f"{summary['time']['steps']} steps, not {steps}"),
                    (p["now"] == want, f"{p['now']} particles, the case inserts {want}"),
                    (p["removed_during_run"] == 0 and p["left_domain"] == 0 and p["outside_domain_now"] == 0,
                     f"particles lost: removed {p['removed_during_run']}, left {p['left_domain']}, "
                     f"outside {p['outside_domain_now']}"),
                    (all(math.isfinite(v) for v in energy.values()), f"non-finite energy: {energy}"),
                    (energy["kinetic_now"] > 0, "nothing moves"),
                ]
                problems += [message for ok, message in checks if not ok]
            print(f"{'FAIL' if problems else 'ok  '} {name} ({steps} steps)")
            for message in problems:
                print("     ", message)
            if problems:
                failures.append(name)
    finally:
        shutil.rmtree(work)
    if failures:
        print("failed:", ", ".join(failures))
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
