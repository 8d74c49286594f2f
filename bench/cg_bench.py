#!/usr/bin/env python3
"""The cost of coarse-graining (issue 14, item 7): `dpmapp cg --from` on a snapshot of about 100,000 particles
with 1, 2 and 3 resolved directions, in nanoseconds per particle per grid point visited.

The snapshot: an FCC packing of about 104,000 equal spheres of 1 mm (30^3 cells of 4, touching), periodic in x and
y, loaded by gravity on a floor for 2,000 steps so that its contacts carry forces; the last step written to hdf5
with its contacts (made once per workdir).

Each configuration is one cg stage on that snapshot, timed by `dpmapp cg` itself (the sums, apart from reading the
snapshots and writing the frames), interleaved and repeated (minimum of --repeat), in one sitting. The
kernel is Lucy's with support radius c; a particle visits every grid point in the box of side 2c about it,
(2c/h)^D points for D resolved directions with spacing h (the kernel is zero on about half of them in 3-D: the
ball's share of the box, pi/6), and each contact the points of its branch's box. Reported: the per-snapshot time
of the stage, the visited points per particle (counted from the grid), and the time per particle per visited
point for the fields with particles only (density, velocity) and with contacts (stress: the line integral along
each branch, ~4.7 per particle, added to the particle pass: per particle and contact per point).

    .venv/bin/python bench/cg_bench.py build/app/dpmapp            # about 3 minutes on a quiet 2-core machine
    .venv/bin/python bench/cg_bench.py build/app/dpmapp --repeat 5 --workdir /tmp/cgbench
"""
import argparse
import math
import pathlib
import re
import subprocess
import tempfile

import yaml

CELLS = 30                     # FCC cells per side: 4 * 30^3 = 108,000 sites, ~104,000 above the floor
SPACING = 1e-3                 # nearest-neighbour distance (m)
SIDE = CELLS * SPACING * math.sqrt(2)
SUPPORT = 2e-3                 # Lucy's support radius c = 2 d
STEPS = 2000                   # of settling under gravity

# name: (average, points per resolved direction, spacing h in units of c)
GRIDS = {
    "1D (z)": ("xy", [int(round(SIDE / (SUPPORT / 8)))], 1 / 8),
    "2D (xz)": ("y", [int(round(SIDE / (SUPPORT / 8)))] * 2, 1 / 8),
    "3D": ("none", [int(round(SIDE / (SUPPORT / 4)))] * 3, 1 / 4),
}
FIELDS = {"particles": ["density", "velocity"], "with contacts": ["density", "velocity", "stress"]}


def snapshot_case():
    # A lattice is never inserted overlapping (its spacing must be at least the largest diameter), so the
    # contacts come from gravity: equal spheres touching on the lattice, loaded by their weight on a floor for
    # STEPS steps (the load reaches the floor in ~1,000 steps: sound crosses 41 mm in ~0.6 ms).
    return {
        "simulation": {"name": "packing", "domain": {"min": [0, 0, 0], "max": [SIDE, SIDE, SIDE + SPACING]},
                       "time_step": 2e-6, "end_time": STEPS * 2e-6, "gravity": [0, 0, -9.81]},
        "species": [{"name": "glass", "density": 2500, "youngs_modulus": 1e7, "poisson_ratio": 0.25}],
        "contact_laws": [{"normal": {"type": "hertz", "restitution": 0.5},
                          "tangential": {"type": "mindlin", "friction": 0.5}}],
        "particles": [{"type": "lattice", "species": ["glass"], "arrangement": "fcc", "spacing": SPACING,
                       "radius": SPACING / 2, "region": {"min": [0, 0, 0.15e-3], "max": [SIDE, SIDE, SIDE]}}],
        "walls": [{"type": "plane", "species": "glass", "point": [0, 0, 0], "normal": [0, 0, 1]}],
        "boundaries": [{"type": "periodic", "axis": ax} for ax in "xy"],
        "outputs": [{"type": "hdf5", "every_steps": STEPS, "contacts": True}],
    }


def stage(average, points, fields):
    s = {"type": "cg", "file": "cg", "average": average, "kernel": "lucy", "width": SUPPORT, "fields": fields,
         "mode": "instantaneous", "formats": ["hdf5"]}
    if points:
        s["points"] = points
    return s


def timed(dpmapp, case_path, run_folder, out):
    """The stage's own times as `dpmapp cg` reports them: (sums, reading the snapshots), in seconds."""
    r = subprocess.run([str(dpmapp), "cg", str(case_path), "--from", str(run_folder), "-o", str(out), "--overwrite"],
                       capture_output=True, text=True)
    if r.returncode != 0:
        raise SystemExit(f"dpmapp cg failed on {case_path}:\n{r.stdout}\n{r.stderr}")
    found = re.search(r"sums ([0-9.]+) s, reading ([0-9.]+) s", r.stdout)
    if not found:
        raise SystemExit(f"no stage timing in the output of dpmapp cg:\n{r.stdout}")
    return float(found.group(1)), float(found.group(2))


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("dpmapp", type=pathlib.Path)
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--workdir", type=pathlib.Path)
    args = ap.parse_args()
    work = args.workdir or pathlib.Path(tempfile.mkdtemp(prefix="cgbench_"))
    work.mkdir(parents=True, exist_ok=True)
    dpmapp = args.dpmapp.resolve()

    base = snapshot_case()
    run_folder = work / "packing"
    if not (run_folder / "particles.h5").exists():
        (work / "packing.yaml").write_text(yaml.safe_dump(base, sort_keys=False))
        subprocess.run([str(dpmapp), "run", str(work / "packing.yaml"), "-o", str(run_folder), "--overwrite"],
                       check=True, capture_output=True)
    import h5py
    with h5py.File(run_folder / "particles.h5", "r") as f:
        snapshots = len(f["time"])
        last = f["snapshots"][f"{snapshots - 1:06d}"]
        particles, contacts = len(last["id"]), len(last["contacts"]["first"])

    configs = {}
    for grid, (average, points, _) in GRIDS.items():
        for kind, fields in FIELDS.items():
            configs[(grid, kind)] = stage(average, points, fields)
    paths = {}
    for key, st in configs.items():
        case = dict(base, stages=[st])
        path = work / f"cg_{len(paths)}.yaml"
        path.write_text(yaml.safe_dump(case, sort_keys=False))
        paths[key] = path
    best = {key: (math.inf, math.inf) for key in configs}
    for _ in range(args.repeat):  # interleaved: the machine's noise falls on every configuration alike
        for key, path in paths.items():
            sums, read = timed(dpmapp, path, run_folder, work / f"out_{path.stem}")
            best[key] = (min(best[key][0], sums), min(best[key][1], read))

    print(f"{particles} particles, {contacts} contacts ({2 * contacts / particles:.1f} per particle), "
          f"{snapshots} snapshot(s); Lucy, c = {SUPPORT * 1e3:g} mm = 2 d; best of {args.repeat}")
    print("| resolved | grid | h | points per particle (box of 2c) | fields | sums per snapshot | reading | "
          "ns per particle per point | ns per (particle + contact) per point |")
    print("|---|---|---|---|---|---|---|---|---|")
    for grid, (average, points, h_over_c) in GRIDS.items():
        dims = len(points)
        h = SIDE / points[0]
        visited = (2 * SUPPORT / h) ** dims  # the box of side 2c about a particle
        for kind in FIELDS:
            sums, read = (t / snapshots for t in best[(grid, kind)])
            per_particle = sums / (particles * visited) * 1e9
            bodies = particles + (contacts if kind == "with contacts" else 0)
            print(f"| {grid} | {' x '.join(map(str, points))} | c/{round(1 / h_over_c)} | {visited:.0f} | {kind} | "
                  f"{sums:.3f} s | {read:.3f} s | {per_particle:.1f} | {sums / (bodies * visited) * 1e9:.1f} |")


if __name__ == "__main__":
    main()
