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


def column_name(header_cell):
    """'time' for the header cell 'time [s]': dpmapp's CSV headers give each column's unit in brackets
    (docs/output-layout.md, "CSV"); the checks name columns without it."""
    return header_cell.split(" [", 1)[0].strip()


def read_csv(path):
    with open(path) as f:
        rows = list(csv.DictReader(f))
    return {column_name(key): [float(r[key]) for r in rows] for key in rows[0]} if rows else {}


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

    def expect_at_least(self, quantity, measured, minimum, source=""):
        """Records measured >= minimum (a bound, not a value with a tolerance)."""
        passed = math.isfinite(measured) and measured >= minimum
        self.results.append((quantity, measured, minimum, f">= {minimum:g}", passed, source))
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


def haff_cooling(ctx, case, label, factors, rel_tol, tolerance_reason):
    """Runs a periodic granular gas (a case like cases/haff_cooling.yaml: one random_box of equal spheres in a
    fully periodic cube, one linear spring-dashpot law given by restitution) and compares its granular
    temperature with Haff's law at t = factor * tau for each factor (validation/REFERENCES.md 3):
        T(t) = T0 / (1 + t/tau)^2,  tau = 6 / ((1 - e^2) w0),  w0 = 24 nu g0 sqrt(T0/m) / (sqrt(pi) d),
        g0 = (1 - nu/2) / (1 - nu)^3 (Carnahan & Starling 1969),
    Haff (1983), J. Fluid Mech. 134, 401; the prefactor as in Brilliantov & Poeschel (2004), Kinetic Theory of
    Granular Gases, ch. 7. Everything is predicted from the case's *input*: e from the contact law, d, the
    density, the count and the box; only T0 is read from the run (the random initial velocities).
    Returns (t, T/T0, tau) for a figure."""
    insertion = case["particles"][0]
    law = case["contact_laws"][0]["normal"]
    e = float(law["restitution"])
    d = 2 * parse_length(insertion["radius"])
    n = int(insertion["count"])
    density = float(case["species"][0]["density"])
    lo, hi = case["simulation"]["domain"]["min"], case["simulation"]["domain"]["max"]
    volume = math.prod(parse_length(b) - parse_length(a) for a, b in zip(lo, hi))
    m = density * math.pi / 6 * d ** 3
    nu = n * math.pi / 6 * d ** 3 / volume
    g0 = (1 - nu / 2) / (1 - nu) ** 3
    series = read_csv(ctx.case(case, label) / "energy.csv")
    t = series["time"]
    temperature = [2 * k / (3 * n) for k in series["translational_energy"]]  # T = (m/3) <v'^2>
    t0 = temperature[0]
    w0 = 24 * nu * g0 * math.sqrt(t0 / m) / (math.sqrt(math.pi) * d)
    tau = 6 / ((1 - e ** 2) * w0)
    tc = float(law["contact_duration"])
    print(f"    N = {n}, nu = {nu:.4f}, g0 = {g0:.4f}, w0 = {w0:.1f} 1/s, w0 t_c = {w0 * tc:.4f}, e = {e} (input), "
          f"tau = {tau * 1e3:.2f} ms, run to {t[-1] / tau:.2f} tau")
    if t[-1] < max(factors) * tau * 0.999:
        raise RuntimeError(f"the run ends at {t[-1] / tau:.3f} tau, before the last comparison at {max(factors)} tau")
    for factor in factors:
        k = min(range(len(t)), key=lambda i: abs(t[i] - factor * tau))
        ctx.expect(f"N = {n}, e = {e}: T/T0 at t = {factor} tau", temperature[k] / t0, 1 / (1 + t[k] / tau) ** 2,
                   rel_tol=rel_tol, source=f"Haff 1983, Carnahan-Starling g0, input e ({tolerance_reason})")
    return t, [x / t0 for x in temperature], tau


def parse_length(value):
    """A length from a case: a number (m) or a string with 'mm' or 'm'."""
    if isinstance(value, (int, float)):
        return float(value)
    number, unit = value.split()
    return float(number) * {"mm": 1e-3, "m": 1.0}[unit]


def plot_haff(ctx, t, ratio, tau):
    axes = ctx.new_figure()
    ax = axes[0][0]
    ax.plot([x / tau for x in t], ratio, label="dpmapp")
    ax.plot([x / tau for x in t], [1 / (1 + x / tau) ** 2 for x in t], "k--", label="Haff's law (input e)")
    ax.set_xlabel("t / tau")
    ax.set_ylabel("T / T0")
    ax.set_yscale("log")
    ax.legend()
