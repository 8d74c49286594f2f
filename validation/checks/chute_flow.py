"""Steady chute flow on a rough base, judged through the coarse-graining stage (issue 14's validation).

A layer of ~1,400 glass beads (about 10 d deep) flows down a rough incline at 26 degrees, periodic in x
(downhill) and y: cases/chute.yaml as committed, started with a plug velocity so that it flows from the start (a
layer at rest only starts above its stopping angle, Pouliquen 1999; the case's comments say what was measured).
Once it is steady, the cg stages average over x, y and a time window and resolve the depth z. Asserted:

1. Momentum balance, pointwise: d<j>/dt + d(rho v_z v)/dz = -d sigma_z./dz + rho g + t at every height (the
   time-averaged fields of one stage, the derivative by central differences on the grid; t the force density of
   the base; d<j>/dt from the momentum at the window's ends), for x and z (Goldhirsch 2010, Weinhart et al. 2012:
   the coarse-grained fields satisfy it exactly in continuous time). What is left: the window is a mean over
   4,000 samples, not a time integral, and the momentum's derivative (the contact forces) fluctuates strongly
   between them (this noise falls as 1/sqrt(samples): with 1,000 samples it was twice as large), plus the finite
   difference, (h/w)^2 / 6 ~ 0.7%. Asserted: below 2% of rho g in the bulk, below 1% of the base's force
   density (the largest term) at every height.
2. Steady uniform flow: -sigma_xz / sigma_zz = tan(theta) in the bulk (integrating the balance from the free
   surface down, both stresses are the weight above times sin and cos; Silbert et al. 2001, Phys. Rev. E 64,
   051302, eq. 2), to 3% (the flow's remaining acceleration, measured as d<j_x>/dt, enters at this order).
3. Density constant with depth in the bulk (Silbert et al. 2001, Fig. 6: constant away from the base and the
   surface): every bulk value within 3% of the bulk's mean.
4. Bagnold's velocity profile u(z) = u_0 + A (H^(3/2) - (H - z)^(3/2)) (Silbert et al. 2001, eq. 6), with the
   surface H where the volume fraction is half the bulk's, fitted to the bulk (u_0 and A free): RMS misfit below
   1% of the speed at the bulk's top, at least twice better than a straight line's, and the exponent, fitted too, within
   1.5 +- 0.2 (near the stopping height profiles turn linear, Silbert et al. 2001 Fig. 9: 0.2 allows for a layer
   of 10 d).
5. The width study (item 6 of issue 14): the fields for Gaussian widths from d/16 to 2 d (`dpmapp cg --from`
   on the run's snapshots, each timed): at the smallest widths the density shows the layering of the grains
   (oscillations with depth), at the largest the profile is smeared at the base and the surface; between, the
   bulk's density, velocity and stress ratio no longer depend on w (scale separation). Asserted: a plateau of
   at least a factor 4 in w (4 steps of sqrt 2) over which the bulk density is smooth (its standard deviation
   over the bulk below 1% of its mean: at smaller w the grains' layering and the noise show) and the density,
   velocity and stress ratio at mid-depth change by less than 1%, 2% and 2% (at larger w the profile's curvature
   and the smeared base and surface change them). The cost against w and grid size is reported (not asserted:
   timings).
Long tier: about 5 minutes.
"""
import math
import pathlib
import subprocess
import time

import h5py
import numpy as np
import yaml

import harness

TIER = "long"
TITLE = "steady chute flow on a rough base: momentum balance, stress ratio tan(theta), Bagnold profile, CG width study"

THETA = 26.0             # degrees: steady for this base and depth (see validation/README.md)
V0 = 0.3                 # m/s, the initial plug velocity downhill
T_END = 4.0              # s
WINDOW = (2.0, 4.0)      # s: the averaging window, after the flow has become steady (from ~1.6 s)
D = 2e-3                 # the mean diameter
ZMAX = 0.03              # the grid's top (the surface is near 21 mm)
POINTS = 150             # h = 0.2 mm = d / 10
WIDTHS = [round(2 ** (k / 2) / 16, 4) for k in range(11)]  # Gaussian standard deviations: 1/16 d to 2 d in
                                                           # steps of sqrt(2)
GRID_SIZES = [50, 150, 450]  # points along z for the cost against the grid's size, at w = 0.5 d
SNAPSHOT_EVERY = 0.05    # s: hdf5 snapshots for the width study (41 of them in the window)


def chute_case():
    case = yaml.safe_load((pathlib.Path(harness.HERE).parent / "cases" / "chute.yaml").read_text())
    g, th = 9.81, math.radians(THETA)
    # The analysis below assumes the case's slope, end time and start; say so if the case changes.
    assert np.allclose(case["simulation"]["gravity"], [g * math.sin(th), 0, -g * math.cos(th)], atol=1e-4), \
        "cases/chute.yaml is no longer at THETA"
    assert case["simulation"]["end_time"] == f"{T_END:g} s"
    assert case["particles"][1]["velocity"] == [V0, 0, 0]
    case["outputs"] = [
        {"type": "energy_series", "interval": 0.02},
        {"type": "hdf5", "interval": SNAPSHOT_EVERY, "contacts": True},
    ]
    grid = {"average": "xy", "points": [POINTS], "max": [0.032, 0.016, ZMAX]}
    case["stages"] = [
        # the time average over the window, sampled every 0.5 ms (4,000 samples: the residual of the balance is
        # the sampling's noise, which falls as 1/sqrt(samples))
        dict(type="cg", file="profile", kernel="gaussian", width_in_diameters=0.5, start=WINDOW[0],
             interval=0.0005, fields=["density", "momentum", "velocity", "stress", "interaction_force",
                                     "kinetic_stress", "volume_fraction", "stress_ratio"], **grid),
        # the momentum at the window's ends, for d<j>/dt
        dict(type="cg", file="ends", kernel="gaussian", width_in_diameters=0.5, mode="instantaneous",
             start=WINDOW[0], interval=WINDOW[1] - WINDOW[0], fields=["momentum"], **grid),
    ]
    return case, grid


def width_case(case, grid, w):
    out = dict(case)
    out["stages"] = [dict(type="cg", file="w", kernel="gaussian", width_in_diameters=w, start=WINDOW[0],
                          fields=["density", "velocity", "stress"], **grid)]
    return out


def frame(path, k=0):
    with h5py.File(path, "r") as f:
        z = f["grid"]["z"][()]
        g = f["frames"][f"{k:06d}"]
        return z, {name: g[name][()] for name in g}


def bulk_range(z, nu):
    """The bulk: from 3 d above the base's top (the glued beads reach 2 mm) to 3 d below the free surface,
    where the volume fraction falls to half its value at mid-depth."""
    mid = nu[(z > 0.008) & (z < 0.012)].mean()
    surface = z[np.nonzero(nu > mid / 2)[0].max()]
    return 0.002 + 3 * D, surface - 3 * D, surface


def fit_power(z, u, surface, exponent=None):
    """Least squares u = C - A (H - z)^a with the flow's surface H fixed (Bagnold's u_0 + A (H^a - (H - z)^a)
    with z from the base is the same line: C = u_0 + A H^a), C and A linear, a on a grid if not given."""
    best = None
    for a in ([exponent] if exponent else np.linspace(0.8, 2.5, 171)):
        basis = np.stack([np.ones_like(z), -(surface - z) ** a], axis=1)
        coef, *_ = np.linalg.lstsq(basis, u, rcond=None)
        rms = math.sqrt(np.mean((basis @ coef - u) ** 2))
        if best is None or rms < best[0]:
            best = (rms, a, coef)
    return best


def run(ctx):
    case, grid = chute_case()
    analyse(ctx, case, grid, ctx.case(case, "chute"))


def analyse(ctx, case, grid, out):
    th = math.radians(THETA)
    g = np.array([9.81 * math.sin(th), 0, -9.81 * math.cos(th)])

    z, f = frame(out / "profile.h5")
    _, start = frame(out / "ends.h5", 0)
    _, end = frame(out / "ends.h5", 1)
    lo, hi, surface = bulk_range(z, f["volume_fraction"])
    bulk = (z >= lo) & (z <= hi)
    rho, j, sigma, t = f["density"], f["momentum"], f["stress"].reshape(-1, 3, 3), f["interaction_force"]
    v = f["velocity"]
    rho_bulk = rho[bulk].mean()

    # 1. Momentum balance at every height (the grid's ends excluded: one-sided there).
    dz = z[1] - z[0]
    djdt = (end["momentum"] - start["momentum"]) / (WINDOW[1] - WINDOW[0])
    flux = rho[:, None] * v[:, 2:3] * v  # rho v_z v (the kinetic stress holds the fluctuations)
    residual = djdt + np.gradient(flux, dz, axis=0) + np.gradient(sigma[:, 2, :], dz, axis=0) - rho[:, None] * g - t
    inner = slice(2, -2)
    scale_x, scale_z = rho_bulk * abs(g[0]), rho_bulk * abs(g[2])
    for k, name, scale in ((0, "x", scale_x), (2, "z", scale_z)):
        ctx.expect(f"momentum balance residual {name} in the bulk, max / (rho g)", np.abs(residual[bulk, k]).max() / scale,
                   0.0, abs_tol=0.02, source="exact for CG fields (Goldhirsch 2010); sampling noise, O(h^2)")
        ctx.expect(f"momentum balance residual {name} at every height, max / max |t| (the base's force density)",
                   np.abs(residual[inner, k]).max() / np.abs(t[:, k]).max(), 0.0, abs_tol=0.01, source="as above")
    accel = np.abs(djdt[bulk, 0]).max() / scale_x

    # 2. Stress ratio on planes parallel to the base.
    ratio = -sigma[bulk, 2, 0] / sigma[bulk, 2, 2]
    ctx.expect("-sigma_xz / sigma_zz in the bulk (mean)", float(ratio.mean()), math.tan(th), rel_tol=0.03,
               source="steady uniform flow: tan(theta) (Silbert et al. 2001)")
    ctx.expect("-sigma_xz / sigma_zz in the bulk (worst point)", float(np.abs(ratio - math.tan(th)).max()), 0.0,
               abs_tol=0.03 * math.tan(th) * 2, source="pointwise, twice the mean's tolerance")

    # 3. Density constant with depth.
    ctx.expect("bulk density: largest deviation from its mean / mean", float(np.abs(rho[bulk] / rho_bulk - 1).max()),
               0.0, abs_tol=0.03, source="Silbert et al. 2001 Fig. 6")

    # 4. Bagnold, with the surface where the volume fraction is half the bulk's.
    u = v[bulk, 0]
    u_surface = v[np.argmin(np.abs(z - hi)), 0]
    rms15, _, coef15 = fit_power(z[bulk], u, surface, exponent=1.5)
    ctx.expect("Bagnold profile (exponent 3/2): RMS misfit / speed at the bulk's top", rms15 / u_surface, 0.0, abs_tol=0.01,
               source="Silbert et al. 2001 eq. 6")
    rms_fit, a_fit, _ = fit_power(z[bulk], u, surface)
    ctx.expect("fitted exponent a of u = C - A (H - z)^a", a_fit, 1.5, abs_tol=0.2, source="Bagnold: 3/2")
    linear, *_ = np.linalg.lstsq(np.stack([np.ones_like(u), z[bulk]], axis=1), u, rcond=None)
    rms_linear = math.sqrt(np.mean((linear[0] + linear[1] * z[bulk] - u) ** 2))
    ctx.expect_at_least("Bagnold fits better than a line: RMS(linear) / RMS(Bagnold)", rms_linear / rms15, 2.0,
                        source="a sheared layer, not a plug or a linear profile")

    # 5. Width study, from the run's snapshots: fields and cost against w, then cost against the grid's size.
    study = {w: width_study_point(ctx, out, case, grid, w, POINTS, lo, hi) for w in WIDTHS}
    grids = {n: width_study_point(ctx, out, case, grid, 0.5, n, lo, hi)["seconds"] for n in GRID_SIZES}
    plateau = widest_plateau(study)
    steps = WIDTHS.index(plateau[1]) - WIDTHS.index(plateau[0])
    ctx.expect_at_least("width study: the plateau's span in steps of sqrt(2) in w (bulk fields within 1%, 2%, 2%; "
                        "smooth)", steps, 4, source="scale separation (Goldhirsch 2010): a factor of 4 in w")

    ctx.markdown = (f"Bulk z in [{lo * 1e3:.1f}, {hi * 1e3:.1f}] mm, surface at {surface * 1e3:.1f} mm "
                    f"({surface / D:.1f} d); bulk density {rho_bulk:.0f} kg/m^3 (volume fraction "
                    f"{f['volume_fraction'][bulk].mean():.3f}); speed at the bulk's top {u_surface:.3f} m/s; remaining "
                    f"acceleration |d<j_x>/dt| at most {accel:.3f} of rho g sin(theta); stress ratio mu = |tau|/p "
                    f"{f['stress_ratio'][bulk].mean():.3f} (not asserted: the normal stresses differ). Velocity profile: "
                    f"RMS misfit of Bagnold's {rms15 / u_surface:.4f}, of a line {rms_linear / u_surface:.4f} (of the "
                    f"speed at the bulk's top); free exponent {a_fit:.2f} (misfit {rms_fit / u_surface:.4f}). Width study "
                    f"plateau: w = {plateau[0]:g} d to {plateau[1]:g} d.\n\n"
                    "| w / d | rho mid (kg/m^3) | u mid (m/s) | -sigma_xz/sigma_zz mid | bulk roughness of rho | "
                    "dpmapp cg time (s) |\n|---|---|---|---|---|---|\n" +
                    "\n".join(f"| {w:g} | {r['rho_mid']:.1f} | {r['u_mid']:.4f} | {r['ratio_mid']:.4f} | "
                              f"{r['roughness']:.4f} | {r['seconds']:.2f} |" for w, r in study.items()) +
                    "\n\nCost against the grid's size at w = 0.5 d (41 snapshots; the process includes building the "
                    "scene and reading the snapshots): " +
                    ", ".join(f"{n} points {sec:.2f} s" for n, sec in grids.items()) + ".")
    plot(ctx, z, f, residual, scale_x, scale_z, lo, hi, th, coef15, surface, study, plateau)


def width_study_point(ctx, out, case, grid, w, points, lo, hi):
    """`dpmapp cg --from` the run with one stage of Gaussian width w (in d) and `points` along z, timed; the
    fields at the grid point nearest mid-depth and the bulk density's roughness (its standard deviation over the
    bulk / its mean: the grains' layering and the noise of too narrow a kernel)."""
    path = ctx.workdir / f"width_{w}_{points}.yaml"
    path.write_text(yaml.safe_dump(width_case(case, dict(grid, points=[points]), w), sort_keys=False))
    dest = ctx.workdir / f"width_{w}_{points}_out"
    began = time.perf_counter()
    subprocess.run([str(ctx.dpmapp), "cg", str(path), "--from", str(out), "-o", str(dest),
                    "--overwrite"], check=True, capture_output=True, text=True)
    seconds = time.perf_counter() - began
    z, f = frame(dest / "w.h5")
    mid = np.argmin(np.abs(z - 0.5 * (lo + hi)))
    bulk = (z >= lo) & (z <= hi)
    s = f["stress"].reshape(-1, 3, 3)
    return {"z": z, "rho": f["density"], "u": f["velocity"][:, 0], "seconds": seconds,
            "rho_mid": f["density"][mid], "u_mid": f["velocity"][mid, 0], "ratio_mid": -s[mid, 2, 0] / s[mid, 2, 2],
            "roughness": f["density"][bulk].std() / f["density"][bulk].mean()}


def widest_plateau(study):
    """The widest range of consecutive widths over which the bulk density is smooth (roughness below 1%) and
    every mid-depth quantity stays within its tolerance of its value at the range's middle width (1% density,
    2% velocity, 2% stress ratio)."""
    widths = list(study)
    best = (widths[0], widths[0])
    for i in range(len(widths)):
        for k in range(i, len(widths)):
            part = widths[i:k + 1]
            ref = study[part[len(part) // 2]]
            ok = all(study[w]["roughness"] < 0.01 and
                     abs(study[w]["rho_mid"] / ref["rho_mid"] - 1) < 0.01 and
                     abs(study[w]["u_mid"] / ref["u_mid"] - 1) < 0.02 and
                     abs(study[w]["ratio_mid"] / ref["ratio_mid"] - 1) < 0.02 for w in part)
            if ok and part[-1] / part[0] > best[1] / best[0]:
                best = (part[0], part[-1])
    return best


def plot(ctx, z, f, residual, scale_x, scale_z, lo, hi, th, coef15, surface, study, plateau):
    axes = ctx.new_figure(2, 3, size=(15, 8.5))
    zz = z * 1e3
    a = axes[0][0]
    a.plot(f["density"], zz, "k-")
    a.axhspan(lo * 1e3, hi * 1e3, color="0.9", label="bulk")
    a.set_xlabel("density (kg/m^3)"), a.set_ylabel("z (mm)"), a.legend(loc="upper left")
    a = axes[0][1]
    zb = np.linspace(lo, hi, 100)
    flowing = f["volume_fraction"] > 0.01  # above the surface a few flying grains make no field
    a.plot(f["velocity"][flowing, 0], zz[flowing], "k-", label="u_x (CG)")
    a.plot(coef15[0] - coef15[1] * (surface - zb) ** 1.5, zb * 1e3, "r--", label="Bagnold fit")
    a.set_xlabel("u_x (m/s)"), a.legend(loc="upper left")
    a = axes[0][2]
    s = f["stress"].reshape(-1, 3, 3)
    a.plot(s[:, 2, 2], zz, label="sigma_zz"), a.plot(-s[:, 2, 0], zz, label="-sigma_xz")
    a.plot(s[:, 0, 0], zz, ":", label="sigma_xx"), a.plot(s[:, 1, 1], zz, ":", label="sigma_yy")
    a.set_xlabel("stress (Pa)"), a.legend()
    a2 = a.twiny()
    bulk = (z >= lo) & (z <= hi)
    a2.plot(-s[bulk, 2, 0] / s[bulk, 2, 2], zz[bulk], "m-"), a2.axvline(math.tan(th), color="m", ls="--")
    a2.set_xlim(0.95 * math.tan(th), 1.05 * math.tan(th))
    a2.set_xlabel("-sigma_xz / sigma_zz in the bulk (magenta; dashed: tan theta; axis +-5%)")
    a = axes[1][0]
    a.plot(residual[:, 0] / scale_x, zz, label="x / (rho g sin)"), a.plot(residual[:, 2] / scale_z, zz, label="z / (rho g cos)")
    a.set_xlim(-0.05, 0.05), a.set_xlabel("momentum balance residual"), a.set_ylabel("z (mm)"), a.legend()
    a = axes[1][1]
    for w, r in study.items():
        a.plot(r["rho"], r["z"] * 1e3, lw=0.8, label=f"w = {w:g} d")
    a.set_xlabel("density (kg/m^3), Gaussian widths"), a.legend(fontsize=7)
    a = axes[1][2]
    ws = np.array(list(study))
    for key, label in (("rho_mid", "density"), ("u_mid", "u_x"), ("ratio_mid", "-sigma_xz/sigma_zz")):
        vals = np.array([study[w][key] for w in ws])
        a.semilogx(ws, vals / vals[len(ws) // 2], "o-", label=label + " at mid-depth (/ value at w = %g d)" % ws[len(ws) // 2])
    a.semilogx(ws, [1 + study[w]["roughness"] for w in ws], "s--", color="0.4", label="1 + bulk roughness of density")
    a.axvspan(plateau[0], plateau[1], color="0.9")
    a.set_xlabel("w / d"), a.set_ylim(0.9, 1.1), a.legend(fontsize=7, loc="upper left")
    a3 = a.twinx()
    a3.semilogx(ws, [study[w]["seconds"] for w in ws], "k:", label="time of dpmapp cg (s)")
    a3.set_ylabel("dpmapp cg time (s), 41 snapshots"), a3.legend(fontsize=7, loc="lower right")
