"""Discharge of a flat-bottomed square silo through a circular orifice: Beverloo's law
    W = C rho_b sqrt(g) (D - k d)^(5/2)
(Beverloo, Leniger & van de Velde 1961, Chem. Eng. Sci. 15, 260; Nedderman 1992, Statics and Kinematics of
Granular Materials, ch. 10: C ~ 0.58, k ~ 1.5, with k in 1-3 over the published data). The mass rate is
measured in a steady window for three orifice sizes D; W^(2/5) is then linear in D, and the fitted line gives
k d where it crosses zero. Asserted: a steady rate in each run, the 5/2 scaling (the three points on one line
in W^(2/5)) and a fitted k in 1-3. About 8,000 beads, 21,000 steps per orifice: long tier."""
import math

import harness

TIER = "long"
TITLE = "silo discharge: Beverloo's (D - k d)^(5/2) over three orifice sizes"

D_PARTICLE = 2e-3          # mean diameter (radius uniform in 0.95-1.05 mm: no crystallisation on the floor)
RHO = 2500.0
SIDE = 0.036               # a square silo: the lattice fills its whole cross-section (a cylinder would waste a
                           # third of the beads); 2.4 times the widest orifice, 10 mm = 5 d of floor around it
ORIFICES = [10e-3, 12.5e-3, 15e-3]  # D = 5, 6.25, 7.5 d: Beverloo's law holds from about D = 5 d
BED_TOP = 0.052            # the FCC lattice's top: a bed about 1.4 silo widths deep, still 1.1 at the end (the
                           # rate does not depend on the fill height above about one silo width; Nedderman 1992)
T_OPEN = 0.06              # the plug below the orifice drops away (the dense lattice has settled by then)
T_STEADY = 0.18            # the rate is measured from here, 0.12 s after opening: the flow has formed (at
                           # D = 5 d the rate still rose by 35% between 0.07 and 0.12 s after opening) ...
T_END = 0.30               # ... to here


def silo_case(orifice):
    half, margin = SIDE / 2, 1.1e-3
    walls = [{"type": "plane", "species": "steel", "point": p, "normal": n} for p, n in [
        ([-half, 0, 0], [1, 0, 0]), ([half, 0, 0], [-1, 0, 0]), ([0, -half, 0], [0, 1, 0]), ([0, half, 0], [0, -1, 0])]]
    return {
        "simulation": {"end_time": T_END, "time_step": 1.4e-5, "gravity": [0, 0, -9.81], "seed": 7,
                       "domain": {"min": [-half, -half, -0.03], "max": [half, half, BED_TOP + 0.005]}},
        "species": [{"name": "glass", "density": RHO}, {"name": "steel", "density": 7800}],
        # Soft contacts (t_c = 7e-4 s, kn = 105 N/m) keep the step count low: the overlap under the Janssen
        # pressure at the floor (rho_b g W / (4 mu K) ~ 600 Pa, ~2.5 mN per contact) is about 1% of d, too small
        # to change the flow. The step is t_c/50, given: the default would be finer to resolve the damping of
        # e = 0.5 exactly, which does not matter for a dense flow. Friction 0.5: the bed forms the usual
        # stagnant zones on the floor.
        "contact_laws": [{"normal": {"type": "linear_spring_dashpot", "restitution": 0.5, "contact_duration": 7e-4},
                          "tangential": {"type": "linear_coulomb", "stiffness": 30, "friction": 0.5}}],
        "particles": [{"type": "lattice", "species": ["glass"], "arrangement": "fcc",
                       "radius": {"type": "uniform", "min": 0.95e-3, "max": 1.05e-3}, "spacing": 2.12e-3,
                       "region": {"min": [-half + margin, -half + margin, margin],
                                  "max": [half - margin, half - margin, BED_TOP]},
                       "random_velocity": 0.05}],
        "walls": walls + [
            # the floor: a flat ring from the orifice's edge to beyond the silo's corners
            {"type": "axisymmetric", "species": "steel", "point": [0, 0, 0], "axis": [0, 0, 1],
             "radii": [orifice / 2, SIDE], "heights": [0, 0]},
            # the plug: a plane under the floor, dropping away at 20 m/s from T_OPEN
            {"type": "plane", "species": "steel", "point": [0, 0, 0], "normal": [0, 0, 1],
             "velocity": [0, 0, f"t > {T_OPEN} ? -20 : 0"]},
        ],
        "boundaries": [{"type": "delete_box", "region": {"min": [-1, -1, -1], "max": [1, 1, -0.015]}}],
        "outputs": [{"type": "energy_series", "every_steps": 100}],
        "stages": [{"type": "final_state"}],
    }


def linear_fit(x, y):
    n = len(x)
    mx, my = sum(x) / n, sum(y) / n
    sxx = sum((a - mx) ** 2 for a in x)
    slope = sum((a - mx) * (b - my) for a, b in zip(x, y)) / sxx
    return slope, my - slope * mx


def run(ctx):
    mass = RHO * math.pi / 6 * D_PARTICLE ** 3 * (1 + 0.05 ** 2)  # mean of r^3 for r uniform in r0 (1 +- 0.05)
    rates, rows = [], []
    axes = ctx.new_figure(1, 2, size=(10, 4))
    for orifice in ORIFICES:
        series = harness.read_csv(ctx.case(silo_case(orifice), f"orifice_{orifice * 1e3:.1f}mm") / "energy.csv")
        t, count = series["time"], series["particles"]
        window = [k for k in range(len(t)) if t[k] >= T_STEADY - 1e-12]
        tw, cw = [t[k] for k in window], [count[k] for k in window]
        slope, _ = linear_fit(tw, cw)
        rate = -slope * mass  # kg/s
        half = len(tw) // 2
        first, second = -linear_fit(tw[:half], cw[:half])[0] * mass, -linear_fit(tw[half:], cw[half:])[0] * mass
        rates.append(rate)
        rows.append(f"| {orifice * 1e3:.1f} mm ({orifice / D_PARTICLE:.1f} d) | {count[0]:.0f} | {cw[0] - cw[-1]:.0f} | "
                    f"{rate * 1e3:.2f} | {first * 1e3:.2f} / {second * 1e3:.2f} |")
        # Steady: the two halves of the window agree within 15%: at D = 5 d only about 60 beads leave per half
        # window (counting noise ~13%). Measured: 1.08, 1.06, 0.93 for D = 5, 6.25, 7.5 d.
        ctx.expect(f"D = {orifice * 1e3:.1f} mm: rate, second half / first half of the window", second / first, 1.0,
                   rel_tol=0.15, source="steady discharge")
        axes[0][0].plot(t, count, label=f"D = {orifice * 1e3:.1f} mm")
    axes[0][0].axvspan(T_STEADY, T_END, color="0.9")
    axes[0][0].set_xlabel("t [s]")
    axes[0][0].set_ylabel("particles in the silo")
    axes[0][0].legend()
    # Beverloo: W^(2/5) = (C rho_b sqrt(g))^(2/5) (D - k d): a line in D through D = k d.
    y = [w ** 0.4 for w in rates]
    slope, intercept = linear_fit(ORIFICES, y)
    k = -intercept / slope / D_PARTICLE
    residual = max(abs(b - (slope * a + intercept)) / b for a, b in zip(ORIFICES, y))
    rho_bulk = 0.6 * RHO  # a random packing; only for the reported C, not asserted
    c = slope ** 2.5 / (rho_bulk * math.sqrt(9.81))
    ctx.expect("Beverloo k (fitted, W^(2/5) linear in D)", k, 2.0, abs_tol=1.0,
               source="Beverloo et al. 1961; Nedderman 1992: k in 1-3")
    # The fitted k also bounds the exponent: rates W ~ (D - 1.5 d)^n over D = 5-7.5 d, fitted as n = 5/2, give
    # k = -1.7 for n = 3/2, 0.3 for n = 2, 2.3 for n = 3, 3.3 for n = 4: only 2 < n < 4 passes. (The three
    # points alone hardly tell the exponent from k: W^(2/5) of a 3/2 law is within 1% of a line.) The residual asserts
    # that the three rates are consistent with one line: 4% in W^(2/5) is 10% in W, about the counting noise
    # of the slowest orifice (~115 beads in the window: 9%). Measured: 2.4%, k = 1.50, C = 0.52 (rho_b = 0.6 rho assumed).
    ctx.expect("largest deviation of W^(2/5) from the fitted line (relative)", residual, 0.0, abs_tol=0.04,
               source="Beverloo 5/2 scaling")
    axes[0][1].plot([o * 1e3 for o in ORIFICES], y, "o", label="dpmapp")
    xs = [k * D_PARTICLE, ORIFICES[-1]]
    axes[0][1].plot([x * 1e3 for x in xs], [slope * x + intercept for x in xs], "k--",
                    label=f"fit: k = {k:.2f}, C = {c:.2f} (rho_b = 0.6 rho)")
    axes[0][1].set_xlabel("orifice diameter D [mm]")
    axes[0][1].set_ylabel("W^(2/5) [(kg/s)^(2/5)]")
    axes[0][1].legend()
    ctx.markdown = "\n".join(["| orifice | beads at start | left in the window | W [g/s] | first / second half [g/s] |",
                              "|---|---|---|---|---|"] + rows +
                             ["", f"Fitted k = {k:.2f}; C = {c:.2f} with an assumed bulk density 0.6 rho "
                                  f"(Nedderman 1992: C ~ 0.58)."])
    print(ctx.markdown)
