"""Breaking size-segregation wave in a moving-bed channel (application S4; Weinhart et al. 2017, MercuryDPM
applications paper, §2.4 and Fig. 2.4): a bidisperse layer (d_l/d_s = 2.4, equal volumes) on a conveyor belt
of held particles inclined at 20°, between end walls, the belt speed driven by a controller so that the centre
of volume stays at L/2. The scene, its parameters, their sources and its cost: cases/moving_bed.yaml (header).

The paper's findings as criteria (their numbers are the design notes' S4 §3, docs/design/APPLICATIONS.md,
which turned the paper's description and Fig. 2.4 into thresholds; the paper gives none itself). Everything
from the second half of the run, t in [T/2, T], after the controller has converged (the first half is the fill,
the belt's spin-up and the segregation forming):
  1. steady state: x_com drifts less than 1 d_s in any 50 time units; the belt speed stays within ±2 % of its
     mean ("the flow remains stationary in the reference lab frame", §2.4);
  2. Fig. 2.4: the small grains' share of the solids volume, phi_s = nu_s/(nu_s + nu_l) from the time- and
     width-averaged CG volume fractions, is > 0.8 over the upslope 20 % of the bed and < 0.2 over the downslope
     20 % (the front); between them a mixed region (0.2 < column phi_s < 0.8) at least 2 kernel radii (4 d_s)
     long: a sharp interface would be blurred by the kernel over less than its diameter 2c = 4 d_s, so a longer
     mixed region is the flow's, not the smoothing's;
  3. the recirculation: in the time-averaged CG u_x(x, z), in every column away from the end walls (2 d_l from
     each: the flow turns at the walls), the bottom of the layer moves upslope (u_x < 0), the top downslope
     (u_x > 0), with a single sign change between: a zero-velocity surface z_0(x) across the channel; and, the
     design notes' "closed recirculation of large particles in the BSS region", in the mixed region the large
     grains' flux sum(nu_l u_x,l) is upslope below z_0 and downslope above it;
  4. the wave is stationary: the phi_s = 0.5 contour moves less than 2 d_s between the two consecutive averaging
     windows of the second half (t = T/2..3T/4 and 3T/4..T). Per level z of the bulk, the contour's position is
     x_lo + the length of the level where phi_s >= 0.5 (for a contour that crosses the level once this is the
     crossing; islands and holes count with their size, so grain-scale patches near phi_s = 0.5 do not make the
     contour jump); the largest change over the levels must be < 2 d_s. Also: the depth-averaged wave position
     (the column phi_s = 0.5 crossing) moves < 2 d_s.
The bulk is where the CG volume fraction is >= 0.3 (half a packing's: the kernel's support reaches out of the
free surface and into the belt, which is not coarse-grained).

The belt speed is not in any output (dpmapp writes no controller series): the check reconstructs it from the
controller's law and measurements.csv (the controller acts every 0.5 time units, the series' interval, so
that every value it read is in the file) and compares the reconstruction with the held particles' velocity in
every hdf5 snapshot (they must agree to 1e-9).

One run of the case: about 5 minutes alone on one core here, 8 beside other jobs (long tier). At the committed
reduced size (W = 5, L = 60, T = 500) the check FAILS on the separated ends, the steadiness of x_com and the
contour (numbers and the investigation: validation/README.md, 'moving_bed'); the recirculation and the belt pass.
It fails in the same way at W = 10 and W = 65/6 (T = 1,000) and at L = 95 (T = 1,600), runs of `case` below.

Re-plotting only: `python validation/checks/moving_bed.py analyse RUN_FOLDER [FIGURE.png]` reads a run of
cases/moving_bed.yaml, or of the same scene at another size, and prints the same numbers (everything is read
from the run's own case.yaml: the channel, the end walls, T, the controller); the validation run itself always
runs the reduced case. Other sizes: `python validation/checks/moving_bed.py case [--W W] [--L L] [--T T]`
prints the scene at that size (scaled_case: the same depth, equal volumes, the belt lattice, the CG over the
second half and its two halves), to run with `dpmapp run` and read with `analyse`; the criteria are the same.
"""
import math
import pathlib
import re
import sys

import yaml

TIER = "long"
TITLE = "breaking size-segregation wave in a moving-bed channel (paper §2.4)"

HERE = pathlib.Path(__file__).resolve().parent
CASE = HERE.parent.parent / "cases" / "moving_bed.yaml"
D_S, D_L = 1.0, 2.4
NU_BULK = 0.3             # the bulk of the layer in the CG fields (see the docstring)
DRIFT_WINDOW = 50.0       # criterion 1: x_com drift < 1 d_s per 50 time units
SOURCE = "design notes S4 §3 (paper §2.4, Fig. 2.4)"


def base_case():
    return yaml.safe_load(CASE.read_text())


def scaled_case(W=None, L=None, T=None, case=None):
    """The scene of cases/moving_bed.yaml (or `case`) at width W, length L and end time T (None: the case's).
    The layer keeps its depth: the grains scale with the bed's area between the end walls (the reduced case's
    1,453 small grains on W x (L - 1.6) = 5 x 58.4), the large count gives equal solid volumes (as weights:
    random_box draws each grain's species from `fractions`, so the counts and volumes vary by draw); W and L must
    be multiples of the belt's lattice spacing (5/6), so that the lattice has no seam; the end walls stay 0.8
    from the ends, the conveyor wraps over [0, L], the controller's target is L/2 (2000 lower for the first
    update, as in the case); the CG stages cover the whole width, x in [0, L] at 0.5 d_s, and t = T/2..T
    (cg_half) and its two halves (cg_windows)."""
    import copy
    base = copy.deepcopy(case if case is not None else base_case())
    sim = base["simulation"]
    lo, hi = sim["domain"]["min"], sim["domain"]["max"]
    W0, L0, T0 = hi[1] - lo[1], hi[0] - lo[0], float(sim["end_time"])
    W = float(W if W is not None else W0)
    L = float(L if L is not None else L0)
    T = float(T if T is not None else T0)
    bed = next(p for p in base["particles"] if p["type"] == "rough_base")
    fill = next(p for p in base["particles"] if p["type"] == "random_box")
    spacing = float(bed["spacing"])
    for name, value in (("W", W), ("L", L)):
        sites = value / spacing
        if abs(sites - round(sites)) > 1e-6:
            raise ValueError(f"{name} = {value:g} is not a multiple of the belt's spacing {spacing:g}")
    gap = 1.6  # the end walls 0.8 from each end
    r_s, r_l = (float(r) for r in fill["radii"])
    small = round(1453 * (W * (L - gap)) / (5.0 * (60.0 - gap)))
    large = round(small * (r_s / r_l) ** 3)
    sim["end_time"] = T
    sim["domain"]["max"] = [L, W, hi[2]]
    fill["fractions"] = [small, large]
    fill["count"] = small + large
    fill["region"]["max"] = [L - 1.3, W, fill["region"]["max"][2]]
    base["motions"][0]["wrap"] = [0, L]
    walls = sorted(base["walls"], key=lambda w: float(w["point"][0]))
    walls[0]["point"][0], walls[-1]["point"][0] = gap / 2, L - gap / 2
    base["controllers"][0]["target"] = f"t < 7.5 ? {L / 2 - 2000:g} : {L / 2:g}"
    for stage in base["stages"]:
        if stage["type"] != "cg":
            continue
        stage["points"][0] = int(round(2 * L))
        stage["max"] = [L, W, stage["max"][2]]
        stage["start"] = T / 2
        if "window" in stage:
            stage["window"] = T / 4
            stage["end"] = T - 0.1
    return base


def geometry(case):
    sim = case["simulation"]
    lo, hi = sim["domain"]["min"], sim["domain"]["max"]
    walls = sorted(float(w["point"][0]) for w in case["walls"])
    return {"L": float(hi[0]) - float(lo[0]), "W": float(hi[1]) - float(lo[1]), "x_lo": walls[0],
            "x_hi": walls[-1], "T": float(sim["end_time"]), "dt": float(sim["time_step"])}


def target_function(text):
    """The controller's target: a number or 't < a ? b : c' (the spin-up of the case)."""
    text = str(text).strip()
    m = re.fullmatch(r"t\s*<\s*([-\d.eE+]+)\s*\?\s*([-\d.eE+]+)\s*:\s*([-\d.eE+]+)", text)
    if m:
        a, b, c = (float(g) for g in m.groups())
        return lambda t: b if t < a else c
    value = float(text)
    return lambda t: value


def read_series(folder):
    import numpy as np
    import csv
    with open(pathlib.Path(folder) / "measurements.csv") as f:
        rows = list(csv.reader(f))
    names = [h.split(" [", 1)[0] for h in rows[0]]
    data = np.array([[float(v) for v in r] for r in rows[1:]])
    return {n: data[:, k] for k, n in enumerate(names)}


def belt_speed(case, series):
    """The controller's output after each of its updates, replayed from the measured values (controller.cpp:
    u = P e + I (acc + e dt) + D de/dt, clamped; acc grows only when not clamped). Returns the belt speed in
    force during the steps after each series row, aligned with series['time']."""
    import numpy as np
    ctl = case["controllers"][0]
    P, I, D = (float(ctl.get(k, 0)) for k in ("proportional", "integral", "derivative"))
    every = int(ctl.get("every_steps", 1))
    low, high = (float(v) for v in ctl.get("limits", [-math.inf, math.inf]))
    target = target_function(ctl["target"])
    dt = every * float(case["simulation"]["time_step"])
    measured = series[ctl["measurement"]]
    speed = float(case["motions"][0]["speed"])  # before the first update
    acc, last, started = 0.0, 0.0, False
    out = np.empty(len(measured))
    for k, (step, t, m) in enumerate(zip(series["step"], series["time"], measured)):
        if step > 0 and int(step) % every == 0:
            error = target(t) - m
            rate = (error - last) / dt if started else 0.0
            trial = P * error + I * (acc + error * dt) + D * rate
            clamped = min(max(trial, low), high)
            if clamped == trial:
                acc += error * dt
            last, started, speed = error, True, clamped
        out[k] = speed
    return out


def belt_from_snapshots(folder):
    """(t, belt velocity along x) from the held particles of every hdf5 snapshot."""
    import h5py
    import numpy as np
    ts, vs = [], []
    with h5py.File(pathlib.Path(folder) / "particles.h5", "r") as f:
        for k, t in enumerate(f["time"][:]):
            s = f["snapshots"][f"{k:06d}"]
            held = s["motion"][:] >= 0
            ts.append(float(t))
            vs.append(float(np.mean(s["velocity"][:][held, 0])))
    return np.array(ts), np.array(vs)


def side_view(folder):
    """The free grains of the last snapshot: x, z, radius, species name."""
    import h5py
    with h5py.File(pathlib.Path(folder) / "particles.h5", "r") as f:
        names = [f["species"][k].attrs["name"] for k in sorted(f["species"])]
        k = len(f["time"]) - 1
        s = f["snapshots"][f"{k:06d}"]
        free = s["motion"][:] < 0
        p = s["position"][:][free]
        return float(f["time"][k]), p[:, 0], p[:, 1], p[:, 2], s["radius"][:][free], [names[i] for i in s["species"][:][free]]


def read_cg(path):
    import h5py
    import numpy as np
    frames = []
    with h5py.File(path, "r") as f:
        x, z = f["grid/x"][:], f["grid/z"][:]
        for key in sorted(f["frames"]):
            fr = f["frames"][key]
            d = {a: float(fr.attrs[a]) for a in ("first_time", "last_time", "samples", "width")}
            d["nu"] = fr["volume_fraction"][:]
            d["nu_s"], d["nu_l"] = fr["small/volume_fraction"][:], fr["large/volume_fraction"][:]
            for name, group in (("", fr), ("_s", fr["small"]), ("_l", fr["large"])):
                v = group["velocity"][:]
                d["u" + name], d["w" + name] = v[..., 0], v[..., 2]
            total = d["nu_s"] + d["nu_l"]
            d["phi"] = np.where(total > 1e-9, d["nu_s"] / np.where(total > 1e-9, total, 1), np.nan)
            d["bulk"] = d["nu"] >= NU_BULK
            d["share"] = d["nu_s"].sum(0) / np.maximum(total.sum(0), 1e-30)  # column phi_s(x)
            frames.append(d)
    return x, z, frames


def crossing(x, values, level):
    """The first x where values falls through level (from upslope), linearly interpolated; nan if none."""
    for i in range(1, len(x)):
        if values[i - 1] >= level > values[i]:
            return x[i - 1] + (x[i] - x[i - 1]) * (values[i - 1] - level) / (values[i - 1] - values[i])
    return float("nan")


def runs(mask):
    """[(start, end)] index ranges (inclusive) of the True runs of a boolean sequence."""
    out, start = [], None
    for i, m in enumerate(list(mask) + [False]):
        if m and start is None:
            start = i
        elif not m and start is not None:
            out.append((start, i - 1))
            start = None
    return out


def analyse(folder, case):
    import numpy as np
    g = geometry(case)
    folder = pathlib.Path(folder)
    r = {"geometry": g}
    T, half = g["T"], g["T"] / 2
    # --- 1. steady state: x_com and the belt
    s = read_series(folder)
    t, xc = s["time"], s["x_com"]
    v = belt_speed(case, s)
    ts, vs = belt_from_snapshots(folder)
    # the snapshot at t_k shows the speed set by the update before it (the one at t_k applies from the next step)
    recon = np.array([v[max(np.searchsorted(t, tk - 1e-9) - 1, 0)] if tk > 0 else float(case["motions"][0]["speed"])
                      for tk in ts])
    r["belt_reconstruction_error"] = float(np.max(np.abs(recon - vs)))
    late = t >= half - 1e-9
    lag = int(round(DRIFT_WINDOW / (t[1] - t[0])))
    idx = np.where(late)[0]
    drift = [abs(xc[k + lag] - xc[k]) for k in idx if k + lag < len(t)]
    r["x_com_drift_max"] = float(max(drift))
    r["x_com_mean_late"] = float(xc[late].mean())
    r["x_com_range_late"] = (float(xc[late].min()), float(xc[late].max()))
    v_late = v[late]
    r["belt_mean_late"] = float(v_late.mean())
    r["belt_dev_late"] = float(np.max(np.abs(v_late - v_late.mean())) / abs(v_late.mean()))
    # when the belt entered its ±2 % band for good
    out_of_band = np.abs(v - r["belt_mean_late"]) > 0.02 * abs(r["belt_mean_late"])
    last_out = np.where(out_of_band)[0][-1] if out_of_band.any() else -1
    r["belt_settled_at"] = float(t[last_out + 1]) if last_out + 1 < len(t) else math.nan
    r["series"] = {"t": t, "x_com": xc, "x_small": s.get("x_small"), "x_large": s.get("x_large"), "v": v,
                   "ts": ts, "vs": vs}
    # --- 2.-3. the time-averaged fields of the second half
    x, z, (avg, *_) = read_cg(folder / "cg_half.h5")
    _, _, windows = read_cg(folder / "cg_windows.h5")
    windows = [w for w in windows if w["samples"] > 1]
    r.update(x=x, z=z, avg=avg, windows=windows)
    dx, dz = x[1] - x[0], z[1] - z[0]
    length = g["x_hi"] - g["x_lo"]
    in_bed = (x >= g["x_lo"]) & (x <= g["x_hi"])
    up = (x >= g["x_lo"]) & (x <= g["x_lo"] + 0.2 * length)
    down = (x >= g["x_hi"] - 0.2 * length) & (x <= g["x_hi"])

    def zone_share(frame, cols):
        return float(frame["nu_s"][:, cols].sum() / (frame["nu_s"][:, cols] + frame["nu_l"][:, cols]).sum())
    r["phi_up"], r["phi_down"] = zone_share(avg, up), zone_share(avg, down)
    r["zones"] = (g["x_lo"] + 0.2 * length, g["x_hi"] - 0.2 * length)
    share = avg["share"]
    mixed = in_bed & (share > 0.2) & (share < 0.8)
    mixed_runs = runs(mixed)
    longest = max(mixed_runs, key=lambda ab: ab[1] - ab[0]) if mixed_runs else None
    r["mixed_runs"] = [(float(x[a] - dx / 2), float(x[b] + dx / 2)) for a, b in mixed_runs]
    r["mixed_length"] = float((longest[1] - longest[0] + 1) * dx) if longest else 0.0
    r["mixed_extent"] = (float(x[longest[0]] - dx / 2), float(x[longest[1]] + dx / 2)) if longest else (math.nan,) * 2
    r["kernel_radius"] = avg["width"]
    # small under large in the mixed region (reported): phi_s of the lower and upper thirds of the bulk
    if longest:
        cols = np.arange(longest[0], longest[1] + 1)
        lower, upper = [], []
        for i in cols:
            b = np.where(avg["bulk"][:, i])[0]
            if len(b) < 3:
                continue
            third = max(1, len(b) // 3)
            lower.append((avg["nu_s"][b[:third], i].sum(), avg["nu_l"][b[:third], i].sum()))
            upper.append((avg["nu_s"][b[-third:], i].sum(), avg["nu_l"][b[-third:], i].sum()))
        r["mixed_phi_lower"] = float(sum(a for a, _ in lower) / sum(a + c for a, c in lower))
        r["mixed_phi_upper"] = float(sum(a for a, _ in upper) / sum(a + c for a, c in upper))
    # 3. recirculation
    interior = (x >= g["x_lo"] + 2 * D_L) & (x <= g["x_hi"] - 2 * D_L)
    z0 = np.full(len(x), np.nan)
    ok, u_bottom, u_top = [], [], []
    for i in np.where(interior)[0]:
        b = np.where(avg["bulk"][:, i])[0]
        if len(b) < 2:
            ok.append(False)
            continue
        b = np.arange(b[0], b[-1] + 1)  # the bulk column from its lowest to its highest point
        u = avg["u"][b, i]
        changes = np.where(np.diff(np.sign(u)) != 0)[0]
        u_bottom.append(u[0])
        u_top.append(u[-1])
        good = u[0] < 0 < u[-1] and len(changes) == 1
        ok.append(good)
        if len(changes) >= 1:
            k = changes[0]
            z0[i] = z[b[k]] + dz * u[k] / (u[k] - u[k + 1])
    r["recirculating_columns"] = (int(sum(ok)), len(ok))
    r["u_bottom_max"], r["u_top_min"] = float(max(u_bottom)), float(min(u_top))
    r["z0"] = z0
    r["z0_range"] = (float(np.nanmin(z0[interior])), float(np.nanmax(z0[interior])))
    # large grains' flux below and above z0 in the mixed region
    if longest:
        below = above = 0.0
        for i in range(longest[0], longest[1] + 1):
            if not math.isfinite(z0[i]):
                continue
            flux = avg["nu_l"][:, i] * avg["u_l"][:, i] * dz
            below += float(flux[z < z0[i]].sum())
            above += float(flux[z >= z0[i]].sum())
        r["large_flux_below"], r["large_flux_above"] = below * dx, above * dx
    # --- 4. the phi_s = 0.5 contour between the two windows
    if len(windows) >= 2:
        a, b = windows[-2], windows[-1]
        shifts, levels = [], []
        for k in range(len(z)):
            common = a["bulk"][k] & b["bulk"][k] & in_bed
            if common.sum() * dx < 0.8 * length:
                continue
            pa = np.nan_to_num(a["phi"][k][common]) >= 0.5
            pb = np.nan_to_num(b["phi"][k][common]) >= 0.5
            shifts.append(abs(float((pa.astype(float) - pb.astype(float)).sum() * dx)))
            levels.append(z[k])
        r["contour_levels"] = levels
        r["contour_shifts"] = shifts
        r["contour_shift_max"] = max(shifts) if shifts else math.nan
        both = a["bulk"] & b["bulk"] & in_bed[None, :]
        flips = (np.nan_to_num(a["phi"]) >= 0.5) != (np.nan_to_num(b["phi"]) >= 0.5)
        depth = both.sum() * dz / (both.any(axis=0).sum())
        r["contour_symmetric_difference"] = float((flips & both).sum() * dx * dz / depth)
        r["wave_positions"] = [crossing(x[in_bed], w["share"][in_bed], 0.5) for w in (a, b)]
        r["wave_shift"] = abs(r["wave_positions"][1] - r["wave_positions"][0])
        r["window_times"] = [(w["first_time"], w["last_time"]) for w in (a, b)]
        r["window_phi"] = [(zone_share(w, up), zone_share(w, down)) for w in (a, b)]
    return r


def criteria(r, record):
    """Records each criterion as (quantity, measured, reference, tolerance, passed, source)."""
    def check(quantity, measured, bound, kind, source):
        passed = math.isfinite(measured) and (measured < bound if kind == "<" else measured > bound)
        record((quantity, measured, bound, f"{kind} {bound:g}", passed, source))
    T = r["geometry"]["T"]
    record(("belt speed reconstructed from measurements.csv = held particles' velocity in the snapshots, max |diff|",
            r["belt_reconstruction_error"], 0.0, "±1e-09", r["belt_reconstruction_error"] <= 1e-9,
            "the controller's law (library/protocol/controller.cpp) replayed"))
    check(f"x_com drift over any {DRIFT_WINDOW:g} time units in t = {T / 2:g}..{T:g} / d_s", r["x_com_drift_max"],
          1.0, "<", SOURCE + ": 1 d_s per 50 time units")
    check(f"belt speed, max |v - mean| / |mean| in t = {T / 2:g}..{T:g} (mean {r['belt_mean_late']:.4f})",
          r["belt_dev_late"], 0.02, "<", SOURCE + ": ±2 %")
    check("phi_s over the upslope 20 % of the bed", r["phi_up"], 0.8, ">", SOURCE + " (Fig. 2.4: small-rich tail)")
    check("phi_s over the downslope 20 % of the bed (the front)", r["phi_down"], 0.2, "<",
          SOURCE + " (Fig. 2.4: large-rich front)")
    check(f"length of the mixed region (0.2 < column phi_s < 0.8) / d_s, at {r['mixed_extent'][0]:.1f}..{r['mixed_extent'][1]:.1f}",
          r["mixed_length"], 2 * r["kernel_radius"], ">",
          SOURCE + "; > the kernel's diameter 2c, over which CG blurs a sharp interface")
    n_ok, n = r["recirculating_columns"]
    record((f"interior columns with u_x < 0 at the bottom, > 0 at the top, one zero-velocity surface ({n_ok} of {n})",
            n_ok / n, 1.0, "all", n_ok == n, SOURCE + " (BSS recirculation)"))
    check("large grains' flux below z_0 in the mixed region (upslope: < 0)", r["large_flux_below"], 0.0, "<",
          SOURCE + " (closed recirculation of large grains in the BSS)")
    check("large grains' flux above z_0 in the mixed region (downslope: > 0)", r["large_flux_above"], 0.0, ">",
          SOURCE + " (closed recirculation of large grains in the BSS)")
    (a0, a1), (b0, b1) = r["window_times"]
    check(f"phi_s = 0.5 contour shift between the windows t = {a0:.0f}..{a1:.0f} and {b0:.0f}..{b1:.0f}, "
          f"max over {len(r['contour_levels'])} levels / d_s", r["contour_shift_max"], 2.0, "<",
          SOURCE + ": < 2 d_s")
    check("depth-averaged wave position (column phi_s = 0.5) shift between the windows / d_s", r["wave_shift"], 2.0,
          "<", SOURCE + ": < 2 d_s")


def table(r):
    g = r["geometry"]
    rows = ["| quantity | value |", "|---|---|",
            f"| channel | L = {g['L']:g}, W = {g['W']:g}, end walls at x = {g['x_lo']:g} and {g['x_hi']:g}, T = {g['T']:g} |",
            f"| belt speed, second half | mean {r['belt_mean_late']:.4f}, max deviation {100 * r['belt_dev_late']:.2f} %, "
            f"within ±2 % of it from t = {r['belt_settled_at']:.1f} on |",
            f"| x_com, second half | mean {r['x_com_mean_late']:.3f} (target {g['L'] / 2:g}), range "
            f"{r['x_com_range_late'][0]:.3f}..{r['x_com_range_late'][1]:.3f}, largest drift in 50: {r['x_com_drift_max']:.3f} |",
            f"| phi_s upslope / downslope 20 % | {r['phi_up']:.3f} / {r['phi_down']:.3f} (windows: "
            + ", ".join(f"{u:.3f} / {d:.3f}" for u, d in r["window_phi"]) + ") |",
            f"| mixed region (column 0.2..0.8) | {', '.join(f'{a:.1f}..{b:.1f}' for a, b in r['mixed_runs'])}; "
            f"phi_s lower / upper third of the bulk there: {r.get('mixed_phi_lower', math.nan):.3f} / "
            f"{r.get('mixed_phi_upper', math.nan):.3f} |",
            f"| zero-velocity surface z_0 | {r['z0_range'][0]:.2f}..{r['z0_range'][1]:.2f}; u_x at the bottom <= "
            f"{r['u_bottom_max']:.3f}, at the top >= {r['u_top_min']:.3f} |",
            f"| large grains' flux in the mixed region | below z_0 {r['large_flux_below']:.3f}, above {r['large_flux_above']:.3f} |",
            f"| phi_s = 0.5 contour between windows | max shift {r['contour_shift_max']:.2f} d_s over {len(r['contour_levels'])} "
            f"levels, mean displacement (symmetric difference / depth) {r['contour_symmetric_difference']:.2f} d_s; "
            f"wave position {r['wave_positions'][0]:.2f} -> {r['wave_positions'][1]:.2f} |"]
    return "\n".join(rows)


def plot(fig, r, folder=None):
    import numpy as np
    from matplotlib import colors
    g = r["geometry"]
    x, z, avg = r["x"], r["z"], r["avg"]
    grid = fig.add_gridspec(4, 2, height_ratios=[1.25, 1.0, 1.0, 0.9])
    zmax = z[np.where(avg["bulk"].any(axis=1))[0][-1]] + 1.5
    # (a) phi_s with the mean velocity's streamlines, the zero-velocity surface and the windows' contours
    ax = fig.add_subplot(grid[0, :])
    phi = np.ma.masked_where(avg["nu"] < 0.1, avg["phi"])
    mesh = ax.pcolormesh(x, z, phi, cmap="RdBu_r", vmin=0, vmax=1, shading="nearest")
    fig.colorbar(mesh, ax=ax, label="phi_s = nu_s / (nu_s + nu_l)", pad=0.01)
    bulk = avg["bulk"]
    u, w = np.where(bulk, avg["u"], 0.0), np.where(bulk, avg["w"], 0.0)
    speed = np.hypot(u, w)
    ax.streamplot(x, z, u, w, color="k", linewidth=0.5 + 2 * speed / max(speed.max(), 1e-9), density=(3.0, 1.2),
                  arrowsize=0.7)
    ax.contour(x, z, np.where(bulk, avg["u"], np.nan), levels=[0], colors="lime", linewidths=1.6)
    styles = ["--", "-"]
    for k, wdw in enumerate(r["windows"][-2:]):
        ax.contour(x, z, np.where(wdw["bulk"], wdw["phi"], np.nan), levels=[0.5], colors="w", linestyles=styles[k],
                   linewidths=1.3)
    for xv in r["zones"]:
        ax.axvline(xv, color="0.3", lw=0.8, ls=":")
    ax.set_ylim(0, zmax)
    ax.set_xlim(0, g["L"])
    ax.set_xlabel("x (downslope)")
    ax.set_ylabel("z")
    (a0, a1), (b0, b1) = r["window_times"]
    ax.set_title(f"phi_s averaged over y and t = {g['T'] / 2:g}..{g['T']:g}; streamlines of the mean velocity; green: "
                 f"u_x = 0; white: phi_s = 0.5 in t = {a0:.0f}..{a1:.0f} (dashed), {b0:.0f}..{b1:.0f} (solid); "
                 f"dotted: the 20 % zones", fontsize=9)
    # (b) the large grains' velocity over their volume fraction
    ax = fig.add_subplot(grid[1, 0])
    nul = np.ma.masked_where(avg["nu"] < 0.1, avg["nu_l"])
    mesh = ax.pcolormesh(x, z, nul, cmap="Blues", vmin=0, vmax=0.6, shading="nearest")
    fig.colorbar(mesh, ax=ax, label="nu_l", pad=0.01)
    sel = (avg["nu_l"] > 0.05)
    X, Z = np.meshgrid(x, z)
    step = (slice(None, None, 2), slice(None, None, 4))
    m = sel[step]
    ax.quiver(X[step][m], Z[step][m], avg["u_l"][step][m], avg["w_l"][step][m], color="k", scale=6, width=0.002)
    ax.plot(x, r["z0"], color="lime", lw=1.2, label="z_0 (u_x = 0)")
    ax.set_ylim(0, zmax)
    ax.set_xlim(0, g["L"])
    ax.set_title("large grains: volume fraction and velocity (CG of the large species)", fontsize=9)
    ax.legend(fontsize=8, loc="upper left")
    # (c) column phi_s(x)
    ax = fig.add_subplot(grid[1, 1])
    ax.plot(x, avg["share"], "k-", lw=1.5, label=f"t = {g['T'] / 2:g}..{g['T']:g}")
    for k, wdw in enumerate(r["windows"][-2:]):
        ax.plot(x, wdw["share"], ls=styles[k], lw=1, label=f"t = {wdw['first_time']:.0f}..{wdw['last_time']:.0f}")
    ax.axhline(0.8, color="r", lw=0.8, ls=":")
    ax.axhline(0.2, color="b", lw=0.8, ls=":")
    ax.axvspan(g["x_lo"], r["zones"][0], color="r", alpha=0.08)
    ax.axvspan(r["zones"][1], g["x_hi"], color="b", alpha=0.08)
    for a, b in r["mixed_runs"]:
        ax.axvspan(a, b, color="0.5", alpha=0.15)
    ax.set_xlim(0, g["L"])
    ax.set_ylim(-0.02, 1.02)
    ax.set_xlabel("x")
    ax.set_ylabel("column phi_s(x)")
    ax.set_title(f"depth-integrated phi_s: upslope 20 % {r['phi_up']:.2f}, downslope 20 % {r['phi_down']:.2f}; "
                 f"grey: mixed", fontsize=9)
    ax.legend(fontsize=8)
    # (d) the grains at the end of the run, seen from the side
    ax = fig.add_subplot(grid[2, :])
    if folder is not None:
        t_end, px, py, pz, pr, names = side_view(folder)
        order = np.argsort(py)
        c = np.array(["tab:red" if n == "small" else "tab:blue" for n in names])
        ax.set_xlim(0, g["L"])
        ax.set_ylim(0, zmax)
        ax.set_aspect("equal")
        ax.apply_aspect()
        scale = ax.get_position().width * fig.get_figwidth() * 72 / g["L"]
        ax.scatter(px[order], pz[order], s=(2 * pr[order] * scale) ** 2 * 0.8, c=c[order], linewidths=0)
        ax.set_title(f"side view at t = {t_end:g} (red small, blue large; all y)", fontsize=9)
    # (e) x_com(t) and (f) the belt speed
    s = r["series"]
    ax = fig.add_subplot(grid[3, 0])
    ax.plot(s["t"], s["x_com"], "k-", lw=1, label="x_com (volume, all)")
    if s["x_small"] is not None:
        ax.plot(s["t"], s["x_small"], "r-", lw=0.8, label="small")
        ax.plot(s["t"], s["x_large"], "b-", lw=0.8, label="large")
    ax.axhline(g["L"] / 2, color="0.5", ls="--", lw=0.8)
    ax.axvspan(g["T"] / 2, g["T"], color="0.5", alpha=0.1)
    ax.set_xlabel("t")
    ax.set_ylabel("x centre of volume")
    ax.legend(fontsize=8, ncol=3)
    ax.set_title(f"x_com: largest drift in 50 time units of the second half {r['x_com_drift_max']:.2f} d_s", fontsize=9)
    ax = fig.add_subplot(grid[3, 1])
    ax.plot(s["t"], s["v"], "k-", lw=1, label="v_belt (controller, replayed)")
    ax.plot(s["ts"], s["vs"], "o", ms=3, mfc="none", label="held particles' velocity (snapshots)")
    mean = r["belt_mean_late"]
    ax.axhspan(mean * 0.98, mean * 1.02, color="g", alpha=0.2, label="±2 % of the second half's mean")
    ax.axvspan(g["T"] / 2, g["T"], color="0.5", alpha=0.1)
    ax.set_xlabel("t")
    ax.set_ylabel("belt speed along x")
    ax.legend(fontsize=8)
    ax.set_title(f"belt: second half mean {mean:.3f}, max deviation {100 * r['belt_dev_late']:.2f} %", fontsize=9)
    return fig


def run(ctx):
    case = base_case()
    folder = ctx.case(case, "moving_bed")
    r = analyse(folder, case)
    criteria(r, lambda row: ctx.results.append(row))
    print(table(r))
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    ctx.figure = plt.figure(figsize=(15, 13))
    plot(ctx.figure, r, folder)
    ctx.markdown = table(r) + (NOTE if r["phi_up"] <= 0.8 or r["phi_down"] >= 0.2 else "")


NOTE = """

(Written when the ends are not separated.) The BSS fills the channel at this reduced size: the large grains that
sink to the small-rich bottom ride the belt almost to the upslope wall before they rise, so the ends stay mixed
and the pattern is still rearranging in the second half; see validation/README.md, 'moving_bed'."""


def main(argv):
    import argparse
    parser = argparse.ArgumentParser(description="S4 moving bed: analyse a run, or print the scene at another size")
    sub = parser.add_subparsers(dest="command", required=True)
    a = sub.add_parser("analyse", help="the criteria, the table and the figure of a run (any size)")
    a.add_argument("folder")
    a.add_argument("figure", nargs="?")
    c = sub.add_parser("case", help="print cases/moving_bed.yaml at another size (scaled_case)")
    c.add_argument("--W", type=float)
    c.add_argument("--L", type=float)
    c.add_argument("--T", type=float)
    c.add_argument("--case", help="the base case file (default cases/moving_bed.yaml)")
    args = parser.parse_args(argv)
    if args.command == "case":
        base = yaml.safe_load(pathlib.Path(args.case).read_text()) if args.case else None
        print(yaml.safe_dump(scaled_case(args.W, args.L, args.T, base), sort_keys=False), end="")
        return
    folder = pathlib.Path(args.folder)
    case = yaml.safe_load((folder / "case.yaml").read_text())
    r = analyse(folder, case)
    rows = []
    criteria(r, rows.append)
    print(table(r))
    for q, m, b, tol, ok, src in rows:
        print(f"  {'PASS' if ok else 'FAIL'} {q}: {m:.4g} ({tol})")
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig = plt.figure(figsize=(15, 13))
    plot(fig, r, folder)
    fig.tight_layout()
    out = args.figure or str(folder / "moving_bed.png")
    fig.savefig(out, dpi=110)
    print(f"figure: {out}")


if __name__ == "__main__":
    main(sys.argv[1:])
