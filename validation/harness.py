"""Shared pieces of the validation checks: run dpmapp on a case, read its CSV output, compare with a
reference value under a stated tolerance, and draw figures.

A check module defines TIER ("fast" or "long"), TITLE, and run(ctx); inside, ctx.case(...) runs a case and
ctx.expect(...) records a comparison. The driver (run_validation.py) prints every comparison, writes
results/<check>.png and results/summary.md, and fails if any comparison fails.
"""
import copy
import csv
import math
import pathlib
import subprocess

import yaml

HERE = pathlib.Path(__file__).resolve().parent


def load_case(name):
    """A committed case of validation/cases/ as a dict, to be varied by a check."""
    return yaml.safe_load((HERE / "cases" / name).read_text())


def variant(case, **changes):
    """A deep copy of `case` with dotted keys changed, e.g. variant(c, **{"simulation.time_step": 1e-6})."""
    out = copy.deepcopy(case)
    for dotted, value in changes.items():
        node = out
        keys = dotted.split(".")
        for k in keys[:-1]:
            node = node[int(k)] if isinstance(node, list) else node[k]
        last = keys[-1]
        if isinstance(node, list):
            node[int(last)] = value
        else:
            node[last] = value
    return out


def read_csv(path):
    with open(path) as f:
        rows = list(csv.DictReader(f))
    return {key: [float(r[key]) for r in rows] for key in rows[0]} if rows else {}


def read_csv_json(path):
    import json
    return json.loads(pathlib.Path(path).read_text())


def split_by_id(trace):
    """{id: columns} from a particle_trace table."""
    ids = sorted(set(int(i) for i in trace["id"]))
    out = {}
    for pid in ids:
        rows = [k for k, i in enumerate(trace["id"]) if int(i) == pid]
        out[pid] = {key: [col[k] for k in rows] for key, col in trace.items()}
    return out


class Context:
    def __init__(self, dpmapp, workdir, name):
        self.dpmapp = dpmapp
        self.workdir = pathlib.Path(workdir) / name
        self.workdir.mkdir(parents=True, exist_ok=True)
        self.name = name
        self.results = []  # (quantity, measured, expected, tolerance, passed, source)
        self.figure = None
        self.wall_seconds = 0.0

    def case(self, case, label):
        """Runs a case dict and returns its output folder."""
        path = self.workdir / f"{label}.yaml"
        path.write_text(yaml.safe_dump(case, sort_keys=False))
        out = self.workdir / f"{label}_out"
        run = subprocess.run([str(self.dpmapp), "run", str(path), "-o", str(out), "--overwrite"],
                             capture_output=True, text=True, timeout=3600)
        if run.returncode != 0:
            raise RuntimeError(f"dpmapp failed on {path}:\n{run.stdout}\n{run.stderr}")
        for line in run.stdout.splitlines():
            if line.startswith("done:") and "wall time" in line:
                self.wall_seconds += float(line.split("wall time")[1].split("s")[0])
        return out

    def expect(self, quantity, measured, expected, rel_tol=None, abs_tol=None, source=""):
        """Records |measured - expected| <= rel_tol*|expected| (or abs_tol)."""
        error = abs(measured - expected)
        allowed = rel_tol * abs(expected) if rel_tol is not None else abs_tol
        passed = math.isfinite(measured) and error <= allowed
        tol = f"{100 * rel_tol:g}%" if rel_tol is not None else f"±{abs_tol:g}"
        self.results.append((quantity, measured, expected, tol, passed, source))
        return passed

    def new_figure(self, rows=1, cols=1, size=(6.4, 4.2)):
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        self.figure, axes = plt.subplots(rows, cols, figsize=size, squeeze=False)
        return axes


def overlap_crossings(times, overlaps):
    """Times where the overlap changes sign, linearly interpolated between samples."""
    out = []
    for k in range(1, len(times)):
        a, b = overlaps[k - 1], overlaps[k]
        if (a <= 0 < b) or (a > 0 >= b):
            out.append(times[k - 1] + (times[k] - times[k - 1]) * (0 - a) / (b - a))
    return out
