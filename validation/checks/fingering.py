"""Fingering of a bidisperse avalanche (application S5; Weinhart et al. 2017, MercuryDPM applications paper,
§2.5 and Fig. 2.5): a mixture of small, slippery and large, rough grains released through a gate down a rough
28° incline. The paper's findings, as criteria on the front line:
  1. with rolling resistance on the large species the front breaks into fingers: >= 2 fingers across the
     width, and a finger amplitude std(x_f(y)) > 5 d_L;
  2. the paper's negative control, no rolling resistance and a very high sliding friction of the large species
     (tan 60° = 1.73, "unphysically high"), gives a straighter front: amplitude < 1/3 of the rolling case, or
     < 2 d_L;
  3. monodisperse controls of each species give no fingers: a straight front, amplitude < 2 d_L.
The base scene is cases/fingering.yaml (its header: parameters, sources, size and cost); the controls are
built from it here (variants()). About 30 minutes for the four runs on one loaded core (measured: 11.3, 8.4, 9.1, 2.2 min): long tier.

The front line x_f(y): the free particles (not the held base) are binned in y (periodic) in bins of width
2 d_L; x_f is the largest x of the *flowing body* in each bin: the largest x of a grain that has at least two
other grains of its bin less than 2 d_L behind it (single grains that roll or bounce ahead of the avalanche on
the rough base are not its front; the rule was fixed before the controls were run). The raw largest x per bin
is reported too.
A finger is a local maximum of x_f(y) (periodic, smoothed over 3 bins) whose prominence, its height above the
higher of the two minima that separate it from a higher maximum, is at least 5 d_L, the amplitude the paper's
criterion asks for. (A first choice, 2 d_L, counted the bin-to-bin roughness of a front that is straight on
the scale of the width: 2 "fingers" in the reduced rolling run, whose std(x_f) is 2 d_L, about the roughness of
any front of grains this size at this bin width. Raising it makes criterion 1 harder, not easier, to pass.)

Re-plotting only: `python validation/checks/fingering.py analyse DIR` reads DIR/<label>_out run folders
made from the cases `python validation/checks/fingering.py write DIR` writes (the same dicts run() runs)
and prints the same numbers and writes the same figure; the validation run itself always runs the cases.
"""
import copy
import math
import pathlib
import sys

import yaml

TIER = "long"
TITLE = "fingering of a bidisperse avalanche: rolling resistance vs sliding friction (paper §2.5)"

HERE = pathlib.Path(__file__).resolve().parent
CASE = HERE.parent.parent / "cases" / "fingering.yaml"
D_L = 0.2                 # mean diameter of the large species (r_L = 0.1 +- 20%)
BIN = 2 * D_L             # y-bin width of the front line
GAP = 2 * D_L             # the front of a bin is the leading grain with CLUSTER - 1 others of the bin within
CLUSTER = 3               # GAP behind it: the flowing body, not single grains rolling ahead of it
PROMINENCE = 5 * D_L      # a finger stands at least this far out of the front on both sides (see the docstring)
LABELS = ["rolling", "sliding_tan60", "mono_small", "mono_large"]
TITLES = {"rolling": "bidisperse, rolling resistance (the case)",
          "sliding_tan60": "negative control: mu_r = 0, mu_L = tan 60",
          "mono_small": "monodisperse small", "mono_large": "monodisperse large"}


def base_case():
    return yaml.safe_load(CASE.read_text())


def variants():
    """The four runs: the case as committed and its controls (each a dict, written as a case file)."""
    case = base_case()
    out = {"rolling": case}
    # The paper's negative control: no rolling resistance on any pair; the large species' (and the base's,
    # which has the large species' values) sliding friction tan 60° = 1.732; mixed pairs the arithmetic mean
    # with the small species' tan 5° = 0.0875, as in the case.
    neg = copy.deepcopy(case)
    mu_small, mu_large = 0.0875, 1.732
    for law in neg["contact_laws"]:
        law.pop("rolling", None)
        pair = set(law["species"])
        if "tangential" in law:
            if pair <= {"large", "base"}:
                law["tangential"]["friction"] = mu_large
            elif "small" in pair and pair != {"small"}:
                law["tangential"]["friction"] = (mu_small + mu_large) / 2
    out["sliding_tan60"] = neg
    # Monodisperse controls: one species in the same reservoir. The large control releases the same solid
    # volume as the mixture (4,605 particles); the small control the same number of particles (15,500), 41% of
    # the volume: the same volume would be 37,900 small particles, 2.4 times the cost (see validation/README.md).
    fill = case["particles"][1]
    mean_volume = {"small": 4 / 3 * math.pi * r3_mean(0.045, 0.055), "large": 4 / 3 * math.pi * r3_mean(0.08, 0.12)}
    released = fill["count"] * (0.8 * mean_volume["small"] + 0.2 * mean_volume["large"])
    for label, k, count in [("mono_small", 0, fill["count"]),
                            ("mono_large", 1, round(released / mean_volume["large"]))]:
        mono = copy.deepcopy(case)
        p = mono["particles"][1]
        p["species"] = [p["species"][k]]
        p["radii"] = [p["radii"][k]]
        p.pop("fractions", None)
        p["count"] = count
        out[label] = mono
    return out


def r3_mean(a, b):
    """E[r^3] for r uniform in [a, b]."""
    return (b ** 4 - a ** 4) / (4 * (b - a))


def read_snapshots(folder):
    """[(t, x, y, z, radius, species)] of the free particles, one per HDF5 snapshot, and the species names."""
    import h5py
    import numpy as np
    out = []
    with h5py.File(pathlib.Path(folder) / "particles.h5", "r") as f:
        names = [f["species"][k].attrs["name"] for k in sorted(f["species"])]
        base = names.index("base")
        for k, t in enumerate(f["time"][:]):
            s = f["snapshots"][f"{k:06d}"]
            species = s["species"][:]
            free = species != base
            p = s["position"][:][free]
            out.append((float(t), p[:, 0], p[:, 1], p[:, 2], s["radius"][:][free], species[free]))
    return out, names


def front_line(x, y, width):
    """x_f per y-bin (the flowing body's leading edge, gap rule) and the raw largest x, as numpy arrays."""
    import numpy as np
    bins = max(1, int(round(width / BIN)))
    index = np.minimum((np.mod(y, width) / (width / bins)).astype(int), bins - 1)
    front, raw = np.full(bins, np.nan), np.full(bins, np.nan)
    for b in range(bins):
        xs = np.sort(x[index == b])[::-1]
        if len(xs) == 0:
            continue
        raw[b] = xs[0]
        k = 0  # the first grain with at least CLUSTER - 1 others within GAP behind it
        while k + CLUSTER - 1 < len(xs) and xs[k] - xs[k + CLUSTER - 1] > GAP:
            k += 1
        front[b] = xs[min(k, len(xs) - 1)]
    return front, raw


def fingers(front):
    """The number of local maxima of the periodic, 3-bin smoothed front with a prominence >= PROMINENCE."""
    import numpy as np
    f = (np.roll(front, 1) + front + np.roll(front, -1)) / 3
    n = len(f)
    count = 0
    for i in range(n):
        if not (f[i] > f[(i - 1) % n] and f[i] >= f[(i + 1) % n]):
            continue
        lows = []
        for step in (1, -1):  # walk each way until a higher point (or all the way round)
            low, j = f[i], i
            for _ in range(n - 1):
                j = (j + step) % n
                if f[j] > f[i]:
                    break
                low = min(low, f[j])
            lows.append(low)
        if f[i] - max(lows) >= PROMINENCE:
            count += 1
    return count


def analyse(folder, width):
    """Per snapshot: t, amplitude std(x_f), mean front, fingers; and the last snapshot's lines and particles."""
    import numpy as np
    snaps, names = read_snapshots(folder)
    series = []
    for t, x, y, z, r, sp in snaps:
        front, raw = front_line(x, y, width)
        series.append((t, float(np.nanstd(front)), float(np.nanmean(front)), fingers(front),
                       float(np.nanstd(raw))))
    t, x, y, z, r, sp = snaps[-1]
    front, raw = front_line(x, y, width)
    return {"series": series, "front": front, "raw": raw, "last": (t, x, y, z, r, sp), "names": names}


def evaluate(results, record):
    """The criteria, on the last snapshot of each run. record(quantity, measured, bound, tolerance text, passed,
    source): one-sided bounds, written into the summary as the bound and '>= 2', '< 5' etc."""
    amp = {k: v["series"][-1][1] / D_L for k, v in results.items()}  # in d_L
    n_f = {k: v["series"][-1][3] for k, v in results.items()}
    paper = "Weinhart et al. 2017 §2.5; S5 criteria"
    # 1. fingers with rolling resistance
    record("rolling: fingers across the width", n_f["rolling"], 2, ">= 2", n_f["rolling"] >= 2, paper)
    record("rolling: amplitude std(x_f) / d_L", amp["rolling"], 5, "> 5", amp["rolling"] > 5, paper)
    # 2. the negative control: straighter (either bound is the paper's "no, or much weaker, fingers")
    ratio = amp["sliding_tan60"] / amp["rolling"] if amp["rolling"] > 0 else float("inf")
    record("negative control: amplitude / d_L (< 2, or the ratio below < 1/3)", amp["sliding_tan60"], 2, "< 2",
           amp["sliding_tan60"] < 2 or ratio < 1 / 3, paper)
    record("negative control: amplitude / rolling case's amplitude", ratio, 1 / 3, "< 1/3 (or the line above)",
           amp["sliding_tan60"] < 2 or ratio < 1 / 3, paper)
    # 3. monodisperse controls: straight fronts
    for label in ("mono_small", "mono_large"):
        record(f"{label}: amplitude / d_L (no fingers)", amp[label], 2, "< 2", amp[label] < 2, paper)
        record(f"{label}: fingers", n_f[label], 0, "= 0", n_f[label] == 0, paper)
    return amp, n_f


def plot(figure_factory, results, width):
    import numpy as np
    fig = figure_factory()
    grid = fig.add_gridspec(3, 4, height_ratios=[1.3, 1.3, 1])
    colours = {"small": "tab:red", "large": "tab:blue"}
    x_hi = max(float(np.nanmax(v["raw"])) for v in results.values()) + 0.5
    for k, label in enumerate(LABELS):
        if label not in results:
            continue
        ax = fig.add_subplot(grid[k // 2, 2 * (k % 2):2 * (k % 2) + 2])
        t, x, y, z, r, sp = results[label]["last"]
        order = np.argsort(z)  # the top of the flow drawn last: the view from above
        names = results[label]["names"]
        c = [colours.get(names[s], "k") for s in sp[order]]
        ax.set_xlim(-3.2, x_hi)
        ax.set_ylim(0, width)
        ax.set_aspect("equal")
        ax.apply_aspect()
        scale = ax.get_position().width * fig.get_figwidth() * 72 / (x_hi + 3.2)  # points per unit length
        ax.scatter(x[order], y[order], s=(2 * r[order] * scale) ** 2, c=c, linewidths=0)
        centres = (np.arange(len(results[label]["front"])) + 0.5) * width / len(results[label]["front"])
        ax.plot(results[label]["front"], centres, "k-", lw=1.2, label="x_f(y)")
        a = results[label]["series"][-1]
        ax.set_title(f"{TITLES[label]}: t = {t:.0f}, std x_f = {a[1] / D_L:.1f} d_L, {a[3]} fingers", fontsize=9)
        ax.set_xlabel("x (downslope)")
        ax.set_ylabel("y")
    ax_f = fig.add_subplot(grid[2, 0:2])
    ax_a = fig.add_subplot(grid[2, 2:4])
    for label in LABELS:
        if label not in results:
            continue
        v = results[label]
        centres = (np.arange(len(v["front"])) + 0.5) * width / len(v["front"])
        ax_f.plot(centres, (v["front"] - np.nanmean(v["front"])) / D_L, "o-", ms=3, label=label)
        s = v["series"]
        ax_a.plot([q[0] for q in s], [q[1] / D_L for q in s], label=label)
    ax_f.set_xlabel("y")
    ax_f.set_ylabel("(x_f - mean) / d_L, last snapshot")
    ax_f.legend(fontsize=8)
    ax_a.axhline(5, color="k", ls="--", lw=0.8)
    ax_a.axhline(2, color="0.5", ls=":", lw=0.8)
    ax_a.set_xlabel("t")
    ax_a.set_ylabel("amplitude std(x_f) / d_L")
    ax_a.legend(fontsize=8)
    return fig


def width_of(case):
    lo, hi = case["simulation"]["domain"]["min"], case["simulation"]["domain"]["max"]
    return float(hi[1]) - float(lo[1])


def run(ctx):
    cases = variants()
    width = width_of(cases["rolling"])
    results = {}
    for label in LABELS:
        results[label] = analyse(ctx.case(cases[label], label), width)
    report(results, lambda *row: ctx.results.append(row))

    def factory():
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        ctx.figure = plt.figure(figsize=(14, 11))
        return ctx.figure
    plot(factory, results, width)
    last = results["rolling"]["series"][-1]
    no_fingers = last[3] < 2 or last[1] <= 5 * D_L
    ctx.markdown = table(results) + (NOTE if no_fingers else "")


NOTE = """

(Written when the rolling case fails criterion 1.) The rolling case formed no fingers: with none, the controls
do not test the paper's finding, and their amplitudes measure the grain-scale roughness of the front line at
bins of 2 d_L (the noise floor of std(x_f)). At the committed reduced size (W = 8 = 40 d_L, released volume 20)
see validation/README.md, 'fingering'."""


def table(results):
    rows = ["| run | free particles | t | amplitude std(x_f) / d_L | max over t | fingers | raw std(max x) / d_L | mean front x |",
            "|---|---|---|---|---|---|---|---|"]
    for label, v in results.items():
        t, amp, mean, nf, raw = v["series"][-1]
        peak = max(q[1] for q in v["series"]) / D_L
        rows.append(f"| {label} | {len(v['last'][1])} | {t:.0f} | {amp / D_L:.2f} | {peak:.2f} | {nf} | "
                    f"{raw / D_L:.2f} | {mean:.2f} |")
    return "\n".join(rows)


def report(results, record):
    amp, n_f = evaluate(results, record)
    print(table(results))
    for label, v in results.items():
        print(f"  {label}: amplitude / d_L over time:",
              " ".join(f"{q[0]:.0f}:{q[1] / D_L:.2f}({q[3]})" for q in v["series"][::3]))
    return amp, n_f


if __name__ == "__main__":
    command, folder = sys.argv[1], pathlib.Path(sys.argv[2])
    if command == "write":
        folder.mkdir(parents=True, exist_ok=True)
        for label, case in variants().items():
            (folder / f"{label}.yaml").write_text(yaml.safe_dump(case, sort_keys=False))
    elif command == "analyse":
        width = width_of(base_case())
        only = sys.argv[3:] or LABELS
        results = {label: analyse(folder / f"{label}_out", width) for label in only
                   if (folder / f"{label}_out" / "particles.h5").exists()}
        if set(LABELS) <= set(results):
            rows = []
            report(results, lambda *row: rows.append(row))
            for q, m, bound, tol, passed, src in rows:
                print(f"  {'PASS' if passed else 'FAIL'} {q}: {m:.4g} ({tol})")
            # the section run_validation.py writes into results/summary.md, in its format
            last = results["rolling"]["series"][-1]
            note = NOTE if (last[3] < 2 or last[1] <= 5 * D_L) else ""
            lines = [f"\n## fingering: {TITLE}\n\n![fingering](fingering.png)\n", table(results) + note + "\n",
                     "| quantity | dpmapp | reference | tolerance | | source |\n|---|---|---|---|---|---|"]
            lines += [f"| {q} | {m:.6g} | {b:.6g} | {tol} | {'PASS' if ok else 'FAIL'} | {src} |"
                      for q, m, b, tol, ok, src in rows]
            (folder / "fingering_summary.md").write_text("\n".join(lines) + "\n")
        else:
            print(table(results))
            for label, v in results.items():
                print(f"  {label}:", " ".join(f"{q[0]:.0f}:{q[1] / D_L:.2f}({q[3]})" for q in v["series"]))
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig = plot(lambda: plt.figure(figsize=(14, 11)), results, width)
        fig.savefig(folder / "fingering.png", dpi=110)
        print(f"figure: {folder / 'fingering.png'}")
