#!/usr/bin/env python3
"""The stiffness sweep of docs/stiffness-guide.md: the drum's dynamic angle of repose and the hopper's
discharge rate for Young's moduli from 1e5 to 1e9 Pa, with the time step and the wall time of each run.

The scenes are cases/drum.yaml and cases/hopper.yaml themselves, shortened (the drum to 1.0 s, the hopper to
0.4 s) and with outputs for the measurement; only `youngs_modulus` of every species changes between runs
(the default time step, t_c/50, follows it). Runs one simulation at a time.

    .venv/bin/python docs/stiffness-guide/measure.py build/app/dpmapp            # the sweep, ~15-20 min here
    .venv/bin/python docs/stiffness-guide/measure.py build/app/dpmapp --plot-only   # figures from results.json
    .venv/bin/python docs/stiffness-guide/measure.py build/app/dpmapp --moduli 1e6 1e7 --work /tmp/sw

Writes results.json, results.md and the PNG figures next to this script (or to --results)."""
import argparse
import copy
import json
import pathlib
import platform
import subprocess
import sys
import tempfile

import numpy as np
import yaml

HERE = pathlib.Path(__file__).resolve().parent
ROOT = HERE.parents[1]
sys.path.insert(0, str(ROOT / "python"))
import dpmapp  # noqa: E402  (the reader in python/, without installing it)

MODULI = [1e5, 1e6, 1e7, 1e8, 1e9]
DRUM_END, DRUM_WINDOW = 1.0, (0.6, 1.0)   # the surface is steady from ~0.5 s (0.25 turn) in cases/drum.yaml
HOPPER_END, HOPPER_WINDOW = 0.4, (0.2, 0.4)  # the plug drops at 0.12 s; the rate is steady from ~0.2 s
HOPPER_STATIC = 0.11                       # a snapshot of the settled bed just before the plug drops


def drum_case(youngs):
    case = yaml.safe_load((ROOT / "cases/drum.yaml").read_text())
    case["simulation"]["end_time"] = DRUM_END
    for s in case["species"]:
        s["youngs_modulus"] = youngs
    # Positions for the angle every 0.05 s; contacts for the overlaps.
    case["outputs"] = [{"type": "hdf5", "interval": 0.05, "contacts": True}]
    return case


def hopper_case(youngs):
    case = yaml.safe_load((ROOT / "cases/hopper.yaml").read_text())
    case["simulation"]["end_time"] = HOPPER_END
    for s in case["species"]:
        s["youngs_modulus"] = youngs
    case["outputs"] = [{"type": "energy_series", "interval": 0.0025},
                       {"type": "hdf5", "interval": HOPPER_STATIC, "contacts": True}]
    return case


def run_case(dpmapp_exe, case, folder):
    folder.mkdir(parents=True, exist_ok=True)
    path = folder / "case.yaml"
    path.write_text(yaml.safe_dump(case, sort_keys=False))
    out = folder / "run"
    done = subprocess.run([str(dpmapp_exe), "run", str(path), "-o", str(out), "--overwrite"],
                          capture_output=True, text=True)
    if done.returncode != 0:
        # A run that fails (e.g. an overlap beyond max_overlap at a very low E) is a result too: reported.
        return None, done.stdout[-2000:] + done.stderr[-2000:]
    return dpmapp.open_run(out), ""


def drum_angles(snapshot):
    """Angle of the bed's free surface from the horizontal, two ways, in degrees:
    com: the direction of the centre of mass from the drum's axis (x-z plane), from the vertical. For a flat
         surface this equals the surface's inclination for any fill (the segment is symmetric about the
         radius normal to its chord).
    surface: a line fitted to the highest bead tops in 2-mm bins of x over the middle 60% of the chord."""
    x, z, r, m = snapshot.position[:, 0], snapshot.position[:, 2], snapshot.radius, snapshot.mass
    com = np.degrees(np.arctan2(-np.average(x, weights=m), -np.average(z, weights=m)))
    # Rotate by the com angle so that the surface is roughly horizontal, bin along it, fit, rotate back.
    a = np.radians(com)
    u = x * np.cos(a) - z * np.sin(a)   # along the surface
    w = x * np.sin(a) + z * np.cos(a)   # normal to it
    half = 0.6 * 0.5 * (u.max() - u.min())
    centre = 0.5 * (u.max() + u.min())
    edges = np.arange(centre - half, centre + half + 1e-12, 0.002)
    us, ws = [], []
    for lo, hi in zip(edges[:-1], edges[1:]):
        inside = (u >= lo) & (u < hi)
        if inside.any():
            k = np.argmax(w[inside] + r[inside])
            us.append(u[inside][k])
            ws.append((w + r)[inside][k])
    slope = np.polyfit(us, ws, 1)[0]
    surface = com - np.degrees(np.arctan(slope))
    return com, surface


def overlaps(snapshot):
    """Mean and largest particle-particle overlap over the mean diameter."""
    c = snapshot.contacts
    between = (c["wall"] < 0) & (c["overlap"] > 0)
    d = 2 * snapshot.radius.mean()
    ov = c["overlap"][between]
    return float(ov.mean() / d), float(ov.max() / d)


def measure_drum(run):
    snaps = run.snapshots()
    com, surf = [], []
    for k in range(len(snaps)):
        s = snaps[k]
        if DRUM_WINDOW[0] - 1e-9 <= s.time <= DRUM_WINDOW[1] + 1e-9:
            a, b = drum_angles(s)
            com.append(a)
            surf.append(b)
    mean_ov, max_ov = overlaps(snaps[-1])
    return {"angle_com_deg": float(np.mean(com)), "angle_com_std": float(np.std(com)),
            "angle_surface_deg": float(np.mean(surf)), "angle_surface_std": float(np.std(surf)),
            "overlap_mean_over_d": mean_ov, "overlap_max_over_d": max_ov, "particles": len(snaps[-1])}


def measure_hopper(run):
    e = run.series("energy")
    t, n = e["time"], e["particles"].astype(float)
    snaps = run.snapshots()
    static = snaps[1]   # t = HOPPER_STATIC: the settled bed, plug still in place
    mass = float(static.mass.mean())
    w = (t >= HOPPER_WINDOW[0] - 1e-9) & (t <= HOPPER_WINDOW[1] + 1e-9)
    slope = np.polyfit(t[w], n[w], 1)[0]
    tw, nw = t[w], n[w]
    h = len(tw) // 2
    first = -np.polyfit(tw[:h], nw[:h], 1)[0] * mass
    second = -np.polyfit(tw[h:], nw[h:], 1)[0] * mass
    mean_ov, max_ov = overlaps(static)
    return {"rate_g_per_s": float(-slope * mass * 1e3), "rate_first_half_g_per_s": float(first * 1e3),
            "rate_second_half_g_per_s": float(second * 1e3), "beads_out_in_window": float(nw[0] - nw[-1]),
            "static_overlap_mean_over_d": mean_ov, "static_overlap_max_over_d": max_ov,
            "particles": int(n[0]), "series": {"time": t.tolist(), "particles": n.tolist()}}


def cost(run):
    s = run.summary
    return {"time_step_s": s["time"]["time_step"], "steps": s["time"]["steps"],
            "wall_seconds": s["cost"]["wall_seconds"]}


def sweep(dpmapp_exe, moduli, work):
    rows = []
    for youngs in moduli:
        for scene, make, measure in [("drum", drum_case, measure_drum), ("hopper", hopper_case, measure_hopper)]:
            print(f"{scene}, E = {youngs:.0e} Pa ...", flush=True)
            run, error = run_case(dpmapp_exe, make(youngs), work / f"{scene}_E{youngs:.0e}")
            row = {"scene": scene, "E_Pa": youngs}
            if run is None:
                row["failed"] = error
                print("  failed:", error.strip().splitlines()[-1] if error.strip() else "?", flush=True)
            else:
                row.update(cost(run))
                row.update(measure(run))
                print("  ", {k: v for k, v in row.items() if k != "series"}, flush=True)
            rows.append(row)
    return rows


def write_table(rows, results):
    by = {(r["scene"], r["E_Pa"]): r for r in rows}
    moduli = sorted({r["E_Pa"] for r in rows})
    lines = ["| E [Pa] | drum: dt [s] | drum: wall [s] | angle, centre of mass [deg] | angle, surface fit [deg] | "
             "drum overlap mean / max [% of d] | hopper: dt [s] | hopper: wall [s] | discharge rate [g/s] | "
             "first / second half [g/s] | static bed overlap mean / max [% of d] |",
             "|---|---|---|---|---|---|---|---|---|---|---|"]
    for youngs in moduli:
        d, h = by.get(("drum", youngs), {}), by.get(("hopper", youngs), {})
        cells = [f"{youngs:.0e}"]
        if "failed" in d or not d:
            cells += ["failed"] * 5
        else:
            cells += [f"{d['time_step_s']:.2e}", f"{d['wall_seconds']:.0f}",
                      f"{d['angle_com_deg']:.1f} ± {d['angle_com_std']:.1f}",
                      f"{d['angle_surface_deg']:.1f} ± {d['angle_surface_std']:.1f}",
                      f"{100 * d['overlap_mean_over_d']:.2g} / {100 * d['overlap_max_over_d']:.2g}"]
        if "failed" in h or not h:
            cells += ["failed"] * 5
        else:
            cells += [f"{h['time_step_s']:.2e}", f"{h['wall_seconds']:.0f}", f"{h['rate_g_per_s']:.1f}",
                      f"{h['rate_first_half_g_per_s']:.1f} / {h['rate_second_half_g_per_s']:.1f}",
                      f"{100 * h['static_overlap_mean_over_d']:.2g} / {100 * h['static_overlap_max_over_d']:.2g}"]
        lines.append("| " + " | ".join(cells) + " |")
    text = "\n".join(lines) + "\n"
    (results / "results.md").write_text(text)
    print(text)


def plot(rows, results):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    ok = [r for r in rows if "failed" not in r]
    drum = sorted([r for r in ok if r["scene"] == "drum"], key=lambda r: r["E_Pa"])
    hopper = sorted([r for r in ok if r["scene"] == "hopper"], key=lambda r: r["E_Pa"])

    fig, ax = plt.subplots(1, 3, figsize=(15, 4.2))
    E = [r["E_Pa"] for r in drum]
    ax[0].errorbar(E, [r["angle_com_deg"] for r in drum], yerr=[r["angle_com_std"] for r in drum], fmt="o-",
                   capsize=3, label="centre of mass")
    ax[0].errorbar(E, [r["angle_surface_deg"] for r in drum], yerr=[r["angle_surface_std"] for r in drum],
                   fmt="s--", capsize=3, label="surface fit")
    ax[0].set_xscale("log")
    ax[0].set_xlabel("Young's modulus E [Pa]")
    ax[0].set_ylabel("dynamic angle of repose [deg]")
    ax[0].set_title("drum (cases/drum.yaml), 0.6-1.0 s")
    ax[0].legend()
    E = [r["E_Pa"] for r in hopper]
    ax[1].plot(E, [r["rate_g_per_s"] for r in hopper], "o-", label="0.2-0.4 s")
    ax[1].plot(E, [r["rate_first_half_g_per_s"] for r in hopper], "v:", label="first half")
    ax[1].plot(E, [r["rate_second_half_g_per_s"] for r in hopper], "^:", label="second half")
    ax[1].set_xscale("log")
    ax[1].set_ylim(0, 1.25 * max(r["rate_first_half_g_per_s"] for r in hopper))
    ax[1].set_xlabel("Young's modulus E [Pa]")
    ax[1].set_ylabel("discharge rate [g/s]")
    ax[1].set_title("hopper (cases/hopper.yaml); 0.1 MPa: stopped, overlap > r/2")
    ax[1].legend(loc="lower right")
    for rs, name, mark in [(drum, "drum, 1.0 s", "o-"), (hopper, "hopper, 0.4 s", "s-")]:
        ax[2].plot([r["E_Pa"] for r in rs], [r["wall_seconds"] for r in rs], mark, label=name)
    ax2 = ax[2].twinx()
    ax2.plot([r["E_Pa"] for r in drum], [r["time_step_s"] for r in drum], "k:", label="drum dt")
    ax2.plot([r["E_Pa"] for r in hopper], [r["time_step_s"] for r in hopper], "k--", label="hopper dt")
    ax2.set_yscale("log")
    ax2.set_ylabel("time step [s] (dotted, dashed)")
    ax[2].set_xscale("log")
    ax[2].set_yscale("log")
    ax[2].set_xlabel("Young's modulus E [Pa]")
    ax[2].set_ylabel("wall time [s]")
    ax[2].set_title("cost (wall clock, 2 shared cores)")
    ax[2].legend(loc="upper left")
    ax2.legend(loc="lower right")
    fig.tight_layout()
    fig.savefig(results / "sweep.png", dpi=110)

    # The overlaps against the estimates of the guide.
    fig, ax = plt.subplots(figsize=(6, 4.2))
    ax.loglog([r["E_Pa"] for r in drum], [r["overlap_mean_over_d"] for r in drum], "o-", label="drum, mean")
    ax.loglog([r["E_Pa"] for r in drum], [r["overlap_max_over_d"] for r in drum], "o:", label="drum, max")
    ax.loglog([r["E_Pa"] for r in hopper], [r["static_overlap_mean_over_d"] for r in hopper], "s-",
              label="hopper static bed, mean")
    ax.loglog([r["E_Pa"] for r in hopper], [r["static_overlap_max_over_d"] for r in hopper], "s:",
              label="hopper static bed, max")
    Es = np.logspace(5, 9, 20)
    ax.loglog(Es, (2500 * 9.81 * 0.02 / Es) ** (2 / 3), "k--", label="(rho g H / E)^(2/3), H = 20 mm")
    ax.axhline(0.01, color="0.6", lw=0.8)
    ax.set_xlabel("Young's modulus E [Pa]")
    ax.set_ylabel("overlap / d")
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(results / "overlaps.png", dpi=110)


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("dpmapp", type=pathlib.Path)
    parser.add_argument("--moduli", type=float, nargs="+", default=MODULI)
    parser.add_argument("--work", type=pathlib.Path, help="run folders (default: a temporary folder, removed)")
    parser.add_argument("--results", type=pathlib.Path, default=HERE)
    parser.add_argument("--plot-only", action="store_true", help="redraw the figures and table from results.json")
    args = parser.parse_args()
    args.results.mkdir(parents=True, exist_ok=True)
    if args.plot_only:
        data = json.loads((args.results / "results.json").read_text())
    else:
        with tempfile.TemporaryDirectory() as tmp:
            rows = sweep(args.dpmapp.resolve(), args.moduli, args.work or pathlib.Path(tmp))
        version = subprocess.run([str(args.dpmapp), "--version"], capture_output=True, text=True).stdout.strip()
        data = {"dpmapp": version, "machine": platform.platform(), "rows": rows}
        (args.results / "results.json").write_text(json.dumps(data, indent=1))
    write_table(data["rows"], args.results)
    plot(data["rows"], args.results)


if __name__ == "__main__":
    main()
