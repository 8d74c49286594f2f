#!/usr/bin/env python3
"""Writes bench/cases/*.yaml from the specification in bench/BENCH.md (run once; the cases are
committed). Kept so that the derived numbers (box sides, particle counts) can be checked and regenerated."""
import math
import pathlib

HERE = pathlib.Path(__file__).resolve().parent
HEADER = """# Benchmark {name} of bench/BENCH.md, physics exactly as specified there (common material:
# monodisperse d = 1 mm, rho = 2500 kg/m^3, kn = 2500 N/m, gn = 5.73e-3 kg/s, kt = 2/7 kn, no tangential
# dashpot, mu = 0.5, no rolling/torsion/cohesion, dt = 1e-6 s, 10,000 steps, no output during the timed steps).
# {what}
# Written by bench/make_cases.py; run by bench/run_bench.py.
"""
MATERIAL = """species:
  - {name: grain, density: 2500 kg/m^3}

contact_laws:
  - species: [grain, grain]
    normal: {type: linear_spring_dashpot, stiffness: 2500 N/m, damping: 5.73e-3 kg/s}
    tangential: {type: linear_coulomb, stiffness: 714.3 N/m, friction: 0.5}

boundaries:
  - {type: periodic, axis: x}
  - {type: periodic, axis: y}
  - {type: periodic, axis: z}

outputs:
  # Two rows: the kinetic energy at the first and at the last step (the physics cross-check).
  - {type: energy_series, every_steps: 10000, file: energy.csv}

checkpoint: {enabled: false}   # nothing written during the timed steps
"""


def box(side):
    return f"{{min: [0, 0, 0], max: [{side:.12g}, {side:.12g}, {side:.12g}]}}"


def simulation(name, side, comment, extra=""):
    return f"""simulation:
  name: {name}
  end_time: 0.01 s        # 10,000 steps of 1e-6 s
  time_step: 1.0e-6 s
  domain: {box(side)}   # {comment}
  seed: 1
{extra}
"""


def write_twin(out, name, text, suffix, setting):
    """The same case with one engine setting changed; run_bench.py runs the two interleaved."""
    twin = text.replace(f"name: {name}\n", f"name: {name}_{suffix}\n").replace("  seed: 1\n", f"  seed: 1\n  {setting}\n")
    (out / f"{name}_{suffix}.yaml").write_text(twin)


def write_general_twin(out, name, text):
    """The same case through the general contact kernel (issue 5 item 4: the cost of generality)."""
    write_twin(out, name, text, "general", "contact_kernel: general   # every slot read per contact, no compiled kernel")


def main():
    out = HERE / "cases"
    out.mkdir(exist_ok=True)
    for n in (20, 40):
        side = n * 1.094e-3
        text = HEADER.format(
            name=f'B1 "cooling gas", n = {n} ({n**3:,} particles)',
            what="Simple cubic lattice, spacing a = 1.094 d (solid fraction 0.40), fully periodic cube of side n a; velocity\n"
            "# components uniform in [-0.1, 0.1] m/s with zero mean; no gravity. Reference KE(end)/KE(0) = 0.171 (translational).")
        text += simulation(f"b1_n{n}", side, f"n a = {n} * 1.094 mm") + MATERIAL
        text += f"""
particles:
  - type: lattice
    species: grain
    radius: 0.5 mm
    spacing: 1.094 mm
    region: {box(side)}
    random_velocity: 0.1 m/s
"""
        (out / f"b1_n{n}.yaml").write_text(text)
        write_general_twin(out, f"b1_n{n}", text)
    for n in (13, 25):
        side = n * 1.02e-3 * math.sqrt(2)
        text = HEADER.format(
            name=f'B2 "dense gas", n = {n} ({4 * n**3:,} particles)',
            what="FCC lattice, nearest-neighbour distance 1.02 d (solid fraction 0.70), 4 n^3 particles, fully periodic cube of\n"
            "# side n 1.02 d sqrt(2); velocities as in B1; no gravity. Reference KE(end)/KE(0) = 0.0091 (n = 13), 0.0092 (n = 25).")
        text += simulation(f"b2_n{n}", side, f"n 1.02 mm sqrt(2), n = {n}") + MATERIAL
        text += f"""
particles:
  - type: lattice
    species: grain
    radius: 0.5 mm
    spacing: 1.02 mm
    arrangement: fcc
    region: {box(side)}
    random_velocity: 0.1 m/s
"""
        (out / f"b2_n{n}.yaml").write_text(text)
        if n == 13:
            write_general_twin(out, f"b2_n{n}", text)
    small_volume = math.pi / 6 * 1e-9
    for r in (1, 2, 5, 10, 20):
        large = max(1, round(8000 / r**3))
        side = ((8000 + large * r**3) * small_volume / 0.30) ** (1 / 3)
        text = HEADER.format(
            name=f'B3 "polydisperse gas", size ratio r = {r}',
            what=f"8,000 spheres of d = 1 mm and round(8000/r^3) = {large} of d = {r} mm, same material; total solid fraction 0.30 in a\n"
            f"# fully periodic cube of side ((8000 + {large} r^3) pi/6 mm^3 / 0.30)^(1/3) = {side * 1e3:.5f} mm; random positions\n"
            "# without overlap (large first); velocities as in B1; no gravity.")
        text += simulation(f"b3_r{r}", side, "solid fraction 0.30") + MATERIAL
        text += f"""
particles:
  - type: random_box
    species: grain
    count: {large}
    radius: {r / 2:g} mm
    region: {box(side)}
    random_velocity: 0.1 m/s
  - type: random_box
    species: grain
    count: 8000
    radius: 0.5 mm
    region: {box(side)}
    random_velocity: 0.1 m/s
    max_attempts: 1000000   # random sequential addition slows down towards 0.30 at r = 1
"""
        (out / f"b3_r{r}.yaml").write_text(text)

    # S1, not in BENCH.md: what sorting by cell buys once the storage order no longer follows space (a
    # mixed scene after a long run; here randomly inserted from the start). 512,000 spheres of the B1
    # material at solid fraction 0.2, 1,000 steps, against the same without sorting.
    side = (512000 * small_volume / 0.2) ** (1 / 3)
    text = HEADER.format(
        name="S1 (sorting study, not in BENCH.md): 512,000 spheres in random storage order",
        what=f"512,000 spheres of d = 1 mm at random positions (random storage order), solid fraction 0.20 in a fully periodic\n"
        f"# cube of side {side * 1e3:.4f} mm; velocities as in B1; no gravity; 1,000 steps. Twin: the same without sorting by cell.")
    text += simulation("s1_random_order", side, "solid fraction 0.20").replace(
        "end_time: 0.01 s        # 10,000 steps", "end_time: 0.001 s       # 1,000 steps") + MATERIAL.replace(
        "every_steps: 10000", "every_steps: 1000")
    text += f"""
particles:
  - type: random_box
    species: grain
    count: 512000
    radius: 0.5 mm
    region: {box(side)}
    random_velocity: 0.1 m/s
"""
    (out / "s1_random_order.yaml").write_text(text)
    write_twin(out, "s1_random_order", text, "unsorted", "sort_every_rebuilds: 0   # storage order as inserted")


if __name__ == "__main__":
    main()
