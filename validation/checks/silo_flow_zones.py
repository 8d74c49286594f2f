"""Coarse-graining of silo flow zones (application S10; Weinhart et al. 2017, MercuryDPM applications paper, §5.1
and Fig. 5.1, after Weinhart et al., "Influence of coarse-graining parameters on the analysis of DEM simulations
of silo flow", Powder Technol. 293 (2016) 138-148). A quasi-2D flat-bottomed silo, periodic in depth, discharges
through a slot; the time-averaged coarse-grained velocity v(x, z) (averaged over the depth y and over a window of
steady discharge) shows the three dense flow regimes the paper names: (i) a stagnant zone at the walls above the
base corners, (ii) a localised shear band, (iii) a fast core above the orifice. The case is
cases/silo_flow_zones.yaml (its header: the physics, the parameters and their sources, the cost); it declares three
`cg` stages on one run, Gaussian kernels of width 0.5 d, 1 d and 2 d, over the same window.

The criteria (design notes APPLICATIONS.md S10 §3, "Checks"; their numbers are the notes', the tolerances' reasons
are in evaluate()):
  1. steady discharge: the mass rate in each half of the window within 5% of the window's rate;
  2. zones, on the 1 d field: |v| < 1% of v_max in the corners next to both side walls above the base; |v| > 50%
     of v_max above the orifice (the core); two bands of normalised shear s > 0.5 between them (one each side,
     flowing, not joined across the centre line), with s = dv_z/dx / max_x |dv_z/dx| at each height (the sign
     taken so that s > 0 in both bands: dv_z/dx < 0 on the left);
  3. a Gaussian fit of s(x) on each side gives the band centre x_c(z), moving outward with height, and the width
     w(z) (the Gaussian's standard deviation) of 2-10 d;
  4. width insensitivity (the subject of the 2016 paper): x_c and w change by < 10% between the CG widths 0.5 d,
     1 d and 2 d, at every analysed height.
The bands are analysed at the heights where they separate a stagnant zone from the flowing grains: from one
orifice width D above the base (below it the grains converge into the outlet and the gradient is the edge of the
outlet jet, narrower than 1 d at the base: the 2 d kernel smears it, "above it [2 d] the band smears", S10 §3)
to the top of the stagnant zone at the walls (measured on the 1 d field; above it the outer grains creep down the
walls and the band bends into the wall layer). The rows outside are drawn and reported, not asserted.
At the committed reduced size criteria 1-3 pass and criterion 4 fails (x_c up to 13%, w up to 24%): the bands are
3-6 d wide, and a 2 d kernel widens a Gaussian band narrower than 4.2 d by more than 10%; the numbers and the
reasons are in validation/README.md ("Silo flow zones") and in the markdown this check writes.

Re-plotting only: `python validation/checks/silo_flow_zones.py analyse RUN_FOLDER` reads a run of the case
(dpmapp run cases/silo_flow_zones.yaml -o RUN_FOLDER) and prints the same numbers and writes the same figure to
RUN_FOLDER/silo_flow_zones.png; the validation run itself always runs the case.
"""
import math
import pathlib
import sys

import yaml

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent.parent))  # harness, also when run as a script
import harness  # noqa: E402

TIER = "long"
TITLE = "S10 silo flow zones (paper §5.1): stagnant zone, shear bands, core from time-averaged CG; CG width 0.5-2 d"

HERE = pathlib.Path(__file__).resolve().parent
CASE = HERE.parent.parent / "cases" / "silo_flow_zones.yaml"
STAGES = [("cg_w05", "0.5 d"), ("cg_w1", "1 d"), ("cg_w2", "2 d")]
REFERENCE = "cg_w1"            # the zones are asserted on the 1 d field
FIT_FLOOR = 0.2                # the Gaussian is fitted where s > 0.2 x its side's peak (contiguous about the peak)
SOURCE = "APPLICATIONS.md S10 §3; Weinhart et al. Powder Technol. 293 (2016)"


# ---------------------------------------------------------------------------------------------------------------
# reading

def base_case():
    return yaml.safe_load(CASE.read_text())


def geometry(case):
    """Wall positions, the orifice's half-width and the CG window, from the case (not repeated here)."""
    walls = case["walls"]
    x_left, x_right = float(walls[0]["point"][0]), float(walls[1]["point"][0])
    plate = [float(c[0]) for c in walls[2]["corners"]]  # walls[2]: the orifice plate, removed by the event
    stage = [s for s in case["stages"] if s["type"] == "cg"][0]
    return {"x_left": x_left, "x_right": x_right, "half_orifice": (max(plate) - min(plate)) / 2,
            "t0": parse_time(stage["start"]), "t1": parse_time(stage["end"])}


def parse_time(value):
    if isinstance(value, (int, float)):
        return float(value)
    number, unit = str(value).split()
    return float(number) * {"s": 1.0, "ms": 1e-3}[unit]


def load_cg(folder, name):
    import h5py
    import numpy as np
    with h5py.File(pathlib.Path(folder) / f"{name}.h5", "r") as f:
        x, z = f["grid/x"][:], f["grid/z"][:]
        frame = f["frames/000000"]
        v = frame["velocity"][:]                                  # (n_z, n_x, 3): y is averaged
        grad = frame["velocity_gradient"][:].reshape(len(z), len(x), 3, 3)   # L_ab = dV_a/dx_b
        out = {"x": x, "z": z, "v": v, "speed": np.linalg.norm(v, axis=-1), "dvz_dx": grad[:, :, 2, 0],
               "phi": frame["volume_fraction"][:], "shear_rate": frame["shear_rate"][:],
               "width": float(frame.attrs["width"]), "samples": int(frame.attrs["samples"]),
               "first": float(frame.attrs["first_time"]), "last": float(frame.attrs["last_time"])}
    # s = dv_z/dx / max_x |dv_z/dx| per height; the sign flipped on the left (x < 0), where v_z falls towards the
    # core (dv_z/dx < 0): s > 0 in both bands
    norm = np.abs(out["dvz_dx"]).max(axis=1, keepdims=True)
    norm[norm == 0] = 1
    out["s"] = out["dvz_dx"] / norm * np.where(x < 0, -1, 1)[None, :]
    return out


def read_snapshot(folder, t):
    import h5py
    import numpy as np
    with h5py.File(pathlib.Path(folder) / "particles.h5", "r") as f:
        times = f["time"][:]
        k = int(np.argmin(abs(times - t)))
        s = f["snapshots"][f"{k:06d}"]
        return float(times[k]), s["position"][:], s["velocity"][:], s["radius"][:]


# ---------------------------------------------------------------------------------------------------------------
# analysis

def linear_fit(x, y):
    """Slope, intercept and the slope's standard error."""
    import numpy as np
    x, y = np.asarray(x, float), np.asarray(y, float)
    a = np.vstack([x, np.ones_like(x)]).T
    (slope, intercept), *_ = np.linalg.lstsq(a, y, rcond=None)
    residual = y - (slope * x + intercept)
    n = len(x)
    se = math.sqrt(float(residual @ residual) / max(n - 2, 1) / float(((x - x.mean()) ** 2).sum())) if n > 2 else 0.0
    return float(slope), float(intercept), se


def discharge(folder, t0, t1):
    """The mass rate from the mass left in the silo (a linear fit over the window and over each half), and the
    time the first grains crossed the plane below the orifice."""
    series = harness.read_csv(pathlib.Path(folder) / "measurements.csv")
    t, m, flux = series["time"], series["in_silo"], series["discharge"]
    window = [k for k in range(len(t)) if t0 - 1e-9 <= t[k] <= t1 + 1e-9]
    tw, mw = [t[k] for k in window], [m[k] for k in window]
    half = len(tw) // 2
    rate = -linear_fit(tw, mw)[0]
    first = -linear_fit(tw[:half + 1], mw[:half + 1])[0]
    second = -linear_fit(tw[half:], mw[half:])[0]
    opened = next((t[k] for k in range(len(t)) if flux[k] > 0), float("nan"))
    return {"t": t, "mass": m, "flux": flux, "rate": rate, "first": first, "second": second, "opened": opened,
            "left": mw[0] - mw[-1], "window": (tw[0], tw[-1])}


def gauss_fit(x, y):
    """Least-squares fit of A exp(-(x - x_c)^2 / (2 w^2)) (Gauss-Newton from the peak and its half width);
    returns A, x_c, w and the rms residual."""
    import numpy as np
    k = int(np.argmax(y))
    above = x[y > 0.5 * y[k]]
    p = np.array([y[k], x[k], max((above.max() - above.min()) / 2.355, abs(x[1] - x[0]))])
    for _ in range(100):
        a, c, w = p
        e = np.exp(-(x - c) ** 2 / (2 * w ** 2))
        jac = np.stack([e, a * e * (x - c) / w ** 2, a * e * (x - c) ** 2 / w ** 3], axis=1)
        step, *_ = np.linalg.lstsq(jac, y - a * e, rcond=None)
        p = p + step
        if np.all(np.abs(step) < 1e-10 * np.maximum(1, np.abs(p))):
            break
    a, c, w = p
    rms = float(np.sqrt(np.mean((y - a * np.exp(-(x - c) ** 2 / (2 * w ** 2))) ** 2)))
    return float(a), float(c), float(abs(w)), rms


def band(x, s_row, side):
    """The band on one side (-1 left, +1 right) of one row: its s > 0.5 interval about the side's peak, and the
    Gaussian fit over the contiguous points about the peak with s > FIT_FLOOR x peak."""
    import numpy as np
    idx = np.where(side * x > 0)[0]
    xs, ys = x[idx], s_row[idx]
    k = int(np.argmax(ys))
    peak = float(ys[k])

    def interval(level):
        lo = hi = k
        while lo > 0 and ys[lo - 1] > level:
            lo -= 1
        while hi < len(ys) - 1 and ys[hi + 1] > level:
            hi += 1
        return lo, hi
    lo5, hi5 = interval(0.5)
    lo, hi = interval(FIT_FLOOR * peak)
    a, c, w, rms = gauss_fit(xs[lo:hi + 1], ys[lo:hi + 1])
    if not (xs.min() <= c <= xs.max() and 0 < w <= xs.max() - xs.min()):  # a fit that ran off: no band
        a, c, w = float("nan"), float("nan"), float("nan")
    return {"peak": peak, "x_peak": float(xs[k]), "above_half": (idx[lo5], idx[hi5]) if peak > 0.5 else None,
            "amplitude": a, "x_c": c, "w": w, "rms": rms, "fit_points": hi - lo + 1}


def stagnant_extent(cg, v_max, geo):
    """The stagnant zone (|v| < 1% v_max) at each wall: its height up the wall (the contiguous run from the base
    in the grid column next to the wall) and its width along the base (the run from the wall in the lowest row)."""
    import numpy as np
    x, z, slow = cg["x"], cg["z"], cg["speed"] < 0.01 * v_max
    out = {}
    for side, col in (("left", 0), ("right", len(x) - 1)):
        k = 0
        while k < len(z) and slow[k, col]:
            k += 1
        height = float(z[k - 1]) if k else 0.0
        step = 1 if col == 0 else -1
        j = col
        while 0 <= j < len(x) and slow[0, j]:
            j += step
        edge = float(x[j - step]) if j != col else float("nan")
        wall = geo["x_left"] if col == 0 else geo["x_right"]
        out[side] = {"height": height, "base_width": abs(wall - edge) if j != col else 0.0, "edge": edge}
    return out


def analyse(folder, case):
    import numpy as np
    geo = geometry(case)
    rate = discharge(folder, geo["t0"], geo["t1"])
    cgs = {name: load_cg(folder, name) for name, _ in STAGES}
    ref = cgs[REFERENCE]
    d = ref["width"]                          # the 1 d stage's width: one number-mean diameter (its first sample)
    x, z = ref["x"], ref["z"]
    v_max = float(ref["speed"].max())
    iz_max, ix_max = np.unravel_index(int(ref["speed"].argmax()), ref["speed"].shape)
    stag = stagnant_extent(ref, v_max, geo)
    # corner patches: 3 d along the base from each wall, 3 d up the wall
    patch = {}
    for side, wall in (("left", geo["x_left"]), ("right", geo["x_right"])):
        mask = (np.abs(x - wall) <= 3 * d)[None, :] & (z <= 3 * d)[:, None]
        patch[side] = float(ref["speed"][mask].max() / v_max)
    # the core: the cells above 50% v_max
    core = ref["speed"] > 0.5 * v_max
    core_x = np.abs(np.broadcast_to(x[None, :], core.shape)[core])
    ic = int(np.argmin(np.abs(x)))
    k = 0
    while k < len(z) and core[k, ic]:
        k += 1
    core_height = float(z[k - 1]) if k else 0.0
    # analysed heights: from D to the top of the lower stagnant zone
    z_lo = 2 * geo["half_orifice"]
    z_hi = min(stag["left"]["height"], stag["right"]["height"])
    rows = [i for i in range(len(z)) if z_lo - 1e-12 <= z[i] <= z_hi + 1e-12]
    # bands: every row from the base to z_hi, on the reference field
    band_rows = []
    for i in range(len(z)):
        if z[i] > z_hi + 1e-12:
            break
        for side in (-1, 1):
            b = band(x, ref["s"][i], side)
            ok = b["above_half"] is not None
            if ok:
                lo, hi = b["above_half"]
                seg = slice(min(lo, hi), max(lo, hi) + 1)
                flowing = bool((ref["speed"][i, seg] >= 0.01 * v_max).all())
                apart = bool((side * x[seg] > 0).all())
                ok = flowing and apart
            band_rows.append((float(z[i]), side, b["peak"], ok))
    fits = {}
    for name, _ in STAGES:
        cg = cgs[name]
        per = {}
        for side in (-1, 1):
            per[side] = [band(cg["x"], cg["s"][i], side) for i in range(len(cg["z"]))]
        fits[name] = per
    return {"geo": geo, "rate": rate, "cgs": cgs, "d": d, "v_max": v_max,
            "v_max_at": (float(x[ix_max]), float(z[iz_max])), "stagnant": stag, "patch": patch,
            "core_height": core_height, "core_half_width": float(core_x.max()) if core_x.size else 0.0,
            "z_lo": z_lo, "z_hi": z_hi, "rows": rows, "band_rows": band_rows, "fits": fits, "folder": folder}


# ---------------------------------------------------------------------------------------------------------------
# criteria

def evaluate(res, record):
    """record(quantity, measured, bound, tolerance text, passed, source), as the summary's rows."""
    import numpy as np
    d, geo, r = res["d"], res["geo"], res["rate"]
    # 1. Steady discharge, ±5% (S10 §3: "Steady discharge to ±5 %"). The rate is the slope of the mass left in the
    # silo over each half of the window against the whole window's; each half sees ~1,000 beads leave, whose
    # counting noise (~3%) is below the tolerance, so a drift of the rate (the bed running low, the flow still
    # forming) is what would fail it.
    for label, value in (("first", r["first"]), ("second", r["second"])):
        rel = value / r["rate"]
        record(f"discharge: rate in the {label} half of the window / whole window", rel, 1.0, "±5%",
               abs(rel - 1) <= 0.05, "APPLICATIONS.md S10 §3 (steady discharge to ±5%)")
    # The window starts after the outlet flow has formed: the orifice opened at least 0.15 s before (the rate of
    # the small silo (cases/silo.yaml) and of hopper_discharge rose for ~0.1 s after opening).
    record("the orifice opened >= 0.15 s before the CG window (s)", r["opened"], geo["t0"] - 0.15,
           f"<= {geo['t0'] - 0.15:g}", r["opened"] <= geo["t0"] - 0.15, "steady window")
    # 2. Zones (S10 §3: "stagnant, |v| < 1 % of v_max, next to both side walls above the base corners; a core with
    # |v| > 50 % of v_max above the orifice; two bands of s > 0.5 between them"). The corner patch is 3 d x 3 d:
    # larger than every CG width, so it is a zone of grains and not the kernel's reach into the wall.
    for side in ("left", "right"):
        record(f"stagnant zone: max |v| / v_max in the {side} corner (3 d x 3 d above the base at the wall)",
               res["patch"][side], 0.01, "< 0.01", res["patch"][side] < 0.01, SOURCE)
    # The core: above the orifice (every cell above 50% v_max within the orifice's width, |x| < D/2) and a zone
    # rather than the outlet's lowest layer (its height on the centre line at least 1 d).
    record("core: largest |x| of a cell with |v| > 0.5 v_max / (D/2)", res["core_half_width"] / geo["half_orifice"],
           1.0, "< 1", res["core_half_width"] < geo["half_orifice"], SOURCE)
    record("core: height of |v| > 0.5 v_max on the centre line / d", res["core_height"] / d, 1.0, ">= 1",
           res["core_height"] >= d, SOURCE)
    # Bands: at every height from the base to the top of the stagnant zone, each side has an interval of s > 0.5
    # that is flowing (no cell of it stagnant) and stays on its side of the centre line (two bands).
    bad = [(zz, side) for zz, side, peak, ok in res["band_rows"] if not ok]
    record("bands: heights (rows x sides) without a flowing band of s > 0.5 on its side, base to stagnant top",
           len(bad), 0, "= 0", not bad, SOURCE)
    # 3. and 4. The Gaussian fits at the analysed heights.
    rows = res["rows"]
    record("analysed heights D..top of the stagnant zone (rows)", len(rows), 5, ">= 5", len(rows) >= 5,
           "enough heights to see x_c(z) move")
    if len(rows) < 2:
        return
    for side, name_side in ((-1, "left"), (1, "right")):
        for name, label in STAGES:
            fit = res["fits"][name][side]
            zs = [float(res["cgs"][name]["z"][i]) for i in rows]
            xc = [abs(fit[i]["x_c"]) for i in rows]
            w = [fit[i]["w"] / d for i in rows]
            finite = all(math.isfinite(v) for v in xc + w)   # a fit that ran off fails every line below
            slope, _, se = linear_fit(zs, xc) if finite else (float("nan"), 0.0, 0.0)
            # Outward with height (S10 §3): the fitted slope of |x_c|(z) positive by more than 3 standard errors,
            # so that grain-scale scatter of the centres cannot pass for it.
            record(f"{name_side} band, CG {label}: d|x_c|/dz (fitted) / 3 standard errors", slope / (3 * se) if se else
                   float("nan"), 1.0, "> 1", finite and slope > 3 * se, SOURCE)
            # A width of a few d, 2-10 d (S10 §3), at every analysed height.
            w_min, w_max = (min(w), max(w)) if finite else (float("nan"), float("nan"))
            record(f"{name_side} band, CG {label}: smallest w / d", w_min, 2.0, ">= 2", finite and w_min >= 2, SOURCE)
            record(f"{name_side} band, CG {label}: largest w / d", w_max, 10.0, "<= 10", finite and w_max <= 10, SOURCE)
        # Width insensitivity (S10 §3, the finding of Weinhart et al. 2016): x_c and w change by < 10% between the
        # CG widths 0.5 d, 1 d and 2 d, at every analysed height: (largest - smallest) / the 1 d value.
        worst_xc, worst_w = 0.0, 0.0
        for i in rows:
            xcs = [abs(res["fits"][name][side][i]["x_c"]) for name, _ in STAGES]
            ws = [res["fits"][name][side][i]["w"] for name, _ in STAGES]
            ref_xc, ref_w = abs(res["fits"][REFERENCE][side][i]["x_c"]), res["fits"][REFERENCE][side][i]["w"]
            if not all(math.isfinite(v) for v in xcs + ws):
                worst_xc = worst_w = float("nan")
                break
            worst_xc = max(worst_xc, (max(xcs) - min(xcs)) / ref_xc)
            worst_w = max(worst_w, (max(ws) - min(ws)) / ref_w)
        record(f"{name_side} band: largest change of x_c over CG 0.5-2 d (relative, any analysed height)", worst_xc,
               0.0, "< 0.10", worst_xc < 0.10, SOURCE)
        record(f"{name_side} band: largest change of w over CG 0.5-2 d (relative, any analysed height)", worst_w,
               0.0, "< 0.10", worst_w < 0.10, SOURCE)


def table(res):
    """A markdown table of x_c and w per analysed height and CG width, and the zone numbers."""
    d, r = res["d"], res["rate"]
    lines = [f"Discharge: {r['rate'] * 1e3:.2f} g/s over t = {r['window'][0]:.2f}-{r['window'][1]:.2f} s "
             f"({r['left'] * 1e3:.1f} g left the silo; halves {r['first'] * 1e3:.2f} / {r['second'] * 1e3:.2f} g/s); "
             f"the orifice opened at {r['opened']:.3f} s. v_max = {res['v_max']:.3f} m/s at x = "
             f"{res['v_max_at'][0] * 1e3:.1f} mm, z = {res['v_max_at'][1] * 1e3:.1f} mm (1 d field). Stagnant zone "
             f"(|v| < 1% v_max): up the walls to z = {res['stagnant']['left']['height'] * 1e3:.1f} / "
             f"{res['stagnant']['right']['height'] * 1e3:.1f} mm (left / right), along the base "
             f"{res['stagnant']['left']['base_width'] * 1e3:.1f} / {res['stagnant']['right']['base_width'] * 1e3:.1f} mm "
             f"from the walls. Core (|v| > 50% v_max): |x| <= {res['core_half_width'] * 1e3:.1f} mm, up to z = "
             f"{res['core_height'] * 1e3:.1f} mm on the centre line. d = {d * 1e3:.3f} mm.", "",
             "| z [mm] | side | " + " | ".join(f"x_c [mm], {lab}" for _, lab in STAGES) + " | "
             + " | ".join(f"w / d, {lab}" for _, lab in STAGES) + " |",
             "|---|---|" + "---|" * (2 * len(STAGES))]
    for i in res["rows"]:
        for side, name_side in ((-1, "left"), (1, "right")):
            fits = [res["fits"][name][side][i] for name, _ in STAGES]
            lines.append(f"| {res['cgs'][REFERENCE]['z'][i] * 1e3:.1f} | {name_side} | "
                         + " | ".join(f"{f['x_c'] * 1e3:.1f}" for f in fits) + " | "
                         + " | ".join(f"{f['w'] / d:.2f}" for f in fits) + " |")
    lines += ["", deconvolution(res)]
    return "\n".join(lines)


def deconvolution(res):
    """Not a criterion: a Gaussian band of standard deviation w_b seen through a Gaussian kernel of width w_cg has
    the width sqrt(w_b^2 + w_cg^2); the band widths with the kernel taken out, w_b = sqrt(w^2 - w_cg^2), per side:
    their largest spread over the three CG widths (relative to the 1 d value) at the analysed heights, and where the
    fitted w changes by 10% or more."""
    d = res["d"]
    out = []
    for side, name_side in ((-1, "left"), (1, "right")):
        worst, where, over = 0.0, None, []
        for i in res["rows"]:
            wb = []
            for name, _ in STAGES:
                w, w_cg = res["fits"][name][side][i]["w"], res["cgs"][name]["width"]
                wb.append(math.sqrt(max(w * w - w_cg * w_cg, 0.0)))
            spread = (max(wb) - min(wb)) / wb[1]
            if spread > worst:
                worst, where = spread, i
            ws = [res["fits"][name][side][i]["w"] for name, _ in STAGES]
            if (max(ws) - min(ws)) / ws[1] >= 0.10:
                over.append(float(res["cgs"][REFERENCE]["z"][i]) * 1e3)
        z_text = f"{min(over):.1f}-{max(over):.1f} mm ({len(over)} of {len(res['rows'])} heights)" if over else "none"
        out.append(f"{name_side} band: deconvolved width w_b = sqrt(w^2 - w_cg^2) spreads by at most {100 * worst:.1f}% "
                   f"over the three CG widths (at z = {float(res['cgs'][REFERENCE]['z'][where]) * 1e3:.1f} mm); "
                   f"the fitted w changes by >= 10% at z = {z_text}.")
    return " ".join(out)


# ---------------------------------------------------------------------------------------------------------------
# figure

def plot(fig, res):
    import numpy as np
    d, geo = res["d"], res["geo"]
    ref = res["cgs"][REFERENCE]
    x_mm, z_mm = ref["x"] * 1e3, ref["z"] * 1e3
    ext = [x_mm[0] - (x_mm[1] - x_mm[0]) / 2, x_mm[-1] + (x_mm[1] - x_mm[0]) / 2,
           z_mm[0] - (z_mm[1] - z_mm[0]) / 2, z_mm[-1] + (z_mm[1] - z_mm[0]) / 2]
    grid = fig.add_gridspec(3, 3, height_ratios=[1.25, 1, 1])
    # snapshot
    ax = fig.add_subplot(grid[0, 0])
    t_snap = 0.5 * (geo["t0"] + geo["t1"])
    try:
        t, p, v, rad = read_snapshot(res["folder"], t_snap)
        speed = np.linalg.norm(v, axis=1)
        order = np.argsort(speed)
        ax.set_xlim(geo["x_left"] * 1e3, geo["x_right"] * 1e3)
        ax.set_ylim(-10, float(p[:, 2].max()) * 1e3 + 3)
        ax.set_aspect("equal")
        ax.apply_aspect()
        scale = ax.get_position().width * fig.get_figwidth() * 72 / ((geo["x_right"] - geo["x_left"]) * 1e3)
        sc = ax.scatter(p[order, 0] * 1e3, p[order, 2] * 1e3, s=(2 * rad[order] * 1e3 * scale) ** 2,
                        c=speed[order] / res["v_max"], cmap="viridis", vmin=0, vmax=0.5, linewidths=0)
        fig.colorbar(sc, ax=ax, label="|v| / v_max (particles)", shrink=0.8)
        ax.set_title(f"snapshot t = {t:.2f} s (all depths)", fontsize=9)
    except (OSError, KeyError):
        ax.set_title("no particles.h5 snapshot", fontsize=9)
    ax.set_xlabel("x [mm]")
    ax.set_ylabel("z [mm]")
    # |v| map with the zone contours
    ax = fig.add_subplot(grid[0, 1])
    im = ax.imshow(ref["speed"] / res["v_max"], origin="lower", extent=ext, cmap="magma", vmin=0, vmax=1,
                   aspect="equal")
    ax.contour(x_mm, z_mm, ref["speed"] / res["v_max"], levels=[0.01, 0.5], colors=["c", "w"], linewidths=1)
    fig.colorbar(im, ax=ax, label="|v| / v_max (CG 1 d)", shrink=0.8)
    ax.set_title("time-averaged |v|: contours 1% (stagnant), 50% (core)", fontsize=9)
    ax.set_xlabel("x [mm]")
    # s map with the band centres
    ax = fig.add_subplot(grid[0, 2])
    im = ax.imshow(ref["s"], origin="lower", extent=ext, cmap="RdBu_r", vmin=-1, vmax=1, aspect="equal")
    ax.contour(x_mm, z_mm, ref["s"], levels=[0.5], colors="k", linewidths=0.8)
    for name, label in STAGES:
        for side in (-1, 1):
            xc = [res["fits"][name][side][i]["x_c"] * 1e3 for i in res["rows"]]
            ax.plot(xc, [z_mm[i] for i in res["rows"]], ".", ms=3, label=f"x_c, CG {label}" if side < 0 else None)
    ax.axhline(res["z_lo"] * 1e3, color="0.4", ls=":", lw=0.8)
    ax.axhline(res["z_hi"] * 1e3, color="0.4", ls=":", lw=0.8)
    fig.colorbar(im, ax=ax, label="s = ±(dv_z/dx) / max_x |dv_z/dx|", shrink=0.8)
    ax.set_title("normalised shear s (CG 1 d); contour s = 0.5", fontsize=9)
    ax.set_xlabel("x [mm]")
    ax.legend(fontsize=6, loc="upper right")
    # x_c(z) and w(z), every row up to the wall region, the analysed range shaded
    ax_c, ax_w = fig.add_subplot(grid[1, 0]), fig.add_subplot(grid[1, 1])
    top = res["z_hi"] + 4 * (res["z_hi"] - res["z_lo"]) / 3
    for k, (name, label) in enumerate(STAGES):
        cg = res["cgs"][name]
        show = [i for i in range(len(cg["z"])) if cg["z"][i] <= top]
        for side, marker in ((-1, "o"), (1, "s")):
            fit = res["fits"][name][side]
            zz = [cg["z"][i] * 1e3 for i in show]
            ax_c.plot(zz, [abs(fit[i]["x_c"]) * 1e3 for i in show], marker, ms=2.5, color=f"C{k}",
                      label=f"CG {label}" if side < 0 else None, ls="-" if side < 0 else "--", lw=0.7)
            ax_w.plot(zz, [fit[i]["w"] / d for i in show], marker, ms=2.5, color=f"C{k}",
                      label=f"CG {label}" if side < 0 else None, ls="-" if side < 0 else "--", lw=0.7)
    for ax in (ax_c, ax_w):
        ax.axvspan(res["z_lo"] * 1e3, res["z_hi"] * 1e3, color="0.9", zorder=0)
        ax.set_xlabel("z [mm] (analysed range shaded; o left, s right)")
    ax_c.axhline(geo["half_orifice"] * 1e3, color="0.5", ls=":", lw=0.8)
    ax_c.set_ylabel("band centre |x_c| [mm]")
    ax_c.legend(fontsize=7)
    ax_w.axhline(2, color="k", ls=":", lw=0.8)
    ax_w.set_ylabel("band width w / d (Gaussian std)")
    ax_w.legend(fontsize=7)
    # discharge
    ax = fig.add_subplot(grid[1, 2])
    r = res["rate"]
    ax.plot(r["t"], [m * 1e3 for m in r["mass"]], "k-", lw=1, label="mass in the silo")
    ax.axvspan(geo["t0"], geo["t1"], color="0.9")
    ax.set_xlabel("t [s]")
    ax.set_ylabel("mass in the silo [g]")
    ax.set_title(f"discharge {r['rate'] * 1e3:.1f} g/s; halves {r['first'] * 1e3:.1f} / {r['second'] * 1e3:.1f} g/s",
                 fontsize=9)
    ax2 = ax.twinx()
    k = 10
    flux = np.convolve(r["flux"], np.ones(k) / k, mode="same")
    ax2.plot(r["t"], flux * 1e3, "C3-", lw=0.8)
    ax2.set_ylabel("mass_flux below the orifice [g/s] (50 ms mean)", color="C3", fontsize=8)
    # s(x) profiles with the fits at three analysed heights
    picks = [res["rows"][0], res["rows"][len(res["rows"]) // 2], res["rows"][-1]] if res["rows"] else []
    for j, i in enumerate(picks):
        ax = fig.add_subplot(grid[2, j])
        for k, (name, label) in enumerate(STAGES):
            cg = res["cgs"][name]
            ax.plot(cg["x"] * 1e3, cg["s"][i], color=f"C{k}", lw=1, label=f"s, CG {label}")
            for side in (-1, 1):
                f = res["fits"][name][side][i]
                xs = cg["x"][side * cg["x"] > 0]
                ax.plot(xs * 1e3, f["amplitude"] * np.exp(-(xs - f["x_c"]) ** 2 / (2 * f["w"] ** 2)), color=f"C{k}",
                        ls="--", lw=0.8)
        ax.axhline(0.5, color="0.5", ls=":", lw=0.8)
        ax.set_title(f"z = {ref['z'][i] * 1e3:.1f} mm: s(x) and Gaussian fits (dashed)", fontsize=9)
        ax.set_xlabel("x [mm]")
        ax.set_ylabel("s")
        if j == 0:
            ax.legend(fontsize=7)


# ---------------------------------------------------------------------------------------------------------------

def run(ctx):
    case = base_case()
    folder = ctx.case(case, "silo_flow_zones")
    res = analyse(folder, case)
    evaluate(res, lambda *row: ctx.results.append(row))
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    ctx.figure = plt.figure(figsize=(15, 13))
    plot(ctx.figure, res)
    ctx.markdown = table(res)
    print(ctx.markdown)


def main(argv):
    if len(argv) != 3 or argv[1] != "analyse":
        print(__doc__)
        return 64
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    folder = pathlib.Path(argv[2])
    res = analyse(folder, base_case())
    failed = 0

    def record(quantity, measured, bound, tol, passed, source):
        nonlocal failed
        failed += not passed
        print(f"  {'PASS' if passed else 'FAIL'} {quantity}: {measured:.6g} vs {bound:.6g} (tol {tol})")
    evaluate(res, record)
    print(table(res))
    fig = plt.figure(figsize=(15, 13))
    plot(fig, res)
    fig.tight_layout()
    fig.savefig(folder / "silo_flow_zones.png", dpi=110)
    print(f"figure: {folder / 'silo_flow_zones.png'}; {failed} failed")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
