"""Hertz normal impact, Chung & Ooi (2011) tests 1-3: maximum overlap, peak force and contact duration of
elastic impacts against Hertz theory, and output against input restitution for Tsuji's damping
(validation/REFERENCES.md 1)."""
import math

import harness

TIER = "fast"
TITLE = "Hertz normal impact (Chung & Ooi tests 1-3)"


def hertz(mred, rred, estar, v):
    delta = (15 * mred * v ** 2 / (16 * estar * math.sqrt(rred))) ** 0.4
    force = 4 / 3 * estar * math.sqrt(rred) * delta ** 1.5
    tc = 2.868 * (mred ** 2 / (rred * estar ** 2 * v)) ** 0.2
    return delta, force, tc


def sphere_mass(rho, r):
    return rho * 4 / 3 * math.pi * r ** 3


def impact(ctx, case, label, wall):
    """Measured (max overlap, peak force, contact duration, restitution) from the trace."""
    trace = harness.split_by_id(harness.read_csv(ctx.case(case, label) / "trace.csv"))
    a = trace[0]
    t = a["time"]
    if wall:
        overlap = [a["radius"][k] - a["x"][k] for k in range(len(t))]  # wall at x = 0, particle above
        e = -a["vx"][-1] / a["vx"][0]
    else:
        b = trace[1]
        overlap = [a["radius"][k] + b["radius"][k] - (b["x"][k] - a["x"][k]) for k in range(len(t))]
        e = -(b["vx"][-1] - a["vx"][-1]) / (b["vx"][0] - a["vx"][0])
    crossings = harness.overlap_crossings(t, overlap)
    tc = crossings[1] - crossings[0] if len(crossings) >= 2 else float("nan")
    peak = max(abs(f) for f in a["fx"])
    return max(overlap), peak, tc, e, t, overlap


def wall_case(base, species, radius, speed, restitution, dt, end):
    """A sphere moving in -x onto a rigid wall at x = 0."""
    return harness.variant(base, **{
        "simulation.time_step": dt, "simulation.end_time": end,
        "species": [species, {"name": "wall", "density": 1, "rigid": True}],
        "contact_laws": [{"normal": {"type": "hertz", "restitution": restitution, "design_speed": speed}}],
        "particles": [{"type": "particle", "species": species["name"], "radius": radius,
                       "position": [radius * 1.00001, 0, 0], "velocity": [-speed, 0, 0]}],
        "walls": [{"type": "plane", "species": "wall", "point": [0, 0, 0], "normal": [1, 0, 0]}],
        "simulation.domain": {"min": [-radius, -4 * radius, -4 * radius], "max": [8 * radius, 4 * radius, 4 * radius]},
    })


def run(ctx):
    base = harness.load_case("hertz_normal_impact.yaml")
    source = "Hertz theory, Chung & Ooi 2011"
    # At dt ~ t_c/500 the sampled maximum and the interpolated duration are within 0.1% of the continuous
    # ones; 0.5% leaves room for the discrete peak and still catches a wrong E*, R* or m* (errors of >= 10%).
    axes = ctx.new_figure(1, 2, size=(11, 4))
    # Test 1: two identical spheres, 10 m/s each (relative speed 20 m/s).
    for name, e_mod, nu, rho in [("glass", 48e9, 0.20, 2800), ("limestone", 20e9, 0.25, 2500)]:
        r = 0.01
        case = harness.variant(base, species=[{"name": "glass", "density": rho, "youngs_modulus": e_mod,
                                               "poisson_ratio": nu}])
        delta, force, tc = hertz(sphere_mass(rho, r) / 2, r / 2, e_mod / (2 * (1 - nu ** 2)), 20.0)
        d, f, c, e, t, overlap = impact(ctx, case, f"t1_{name}", wall=False)
        ctx.expect(f"T1 {name}: max overlap [m]", d, delta, rel_tol=5e-3, source=source)
        ctx.expect(f"T1 {name}: peak force [N]", f, force, rel_tol=5e-3, source=source)
        ctx.expect(f"T1 {name}: contact duration [s]", c, tc, rel_tol=5e-3, source=source)
        ctx.expect(f"T1 {name}: restitution (elastic)", e, 1.0, abs_tol=1e-3, source=source)
        axes[0][0].plot([1e6 * x for x in t], [1e6 * o for o in overlap], label=f"T1 {name}")
    # Test 2: sphere on a rigid wall, R = 0.1 m, 0.2 m/s.
    for name, e_mod, nu, rho in [("al_alloy", 70e9, 0.30, 2699), ("mg_alloy", 40e9, 0.35, 1800)]:
        r, v = 0.1, 0.2
        delta, force, tc = hertz(sphere_mass(rho, r), r, e_mod / (1 - nu ** 2), v)
        species = {"name": name, "density": rho, "youngs_modulus": e_mod, "poisson_ratio": nu}
        case = wall_case(base, species, r, v, 1.0, tc / 500, 1.5 * tc)
        d, f, c, e, t, overlap = impact(ctx, case, f"t2_{name}", wall=True)
        ctx.expect(f"T2 {name}: max overlap [m]", d, delta, rel_tol=5e-3, source=source)
        ctx.expect(f"T2 {name}: peak force [N]", f, force, rel_tol=5e-3, source=source)
        ctx.expect(f"T2 {name}: contact duration [s]", c, tc, rel_tol=5e-3, source=source)
    axes[0][0].set_xlabel("t [us]")
    axes[0][0].set_ylabel("overlap [um]")
    axes[0][0].legend()
    # Test 3: restitution sweep, R = 2.5 mm at 3.9 m/s onto a rigid wall. Tsuji's alpha(e) is a polynomial
    # fit whose output reproduces its input to about 1e-3 (measured: 5e-4); 0.005 allows for that fit error.
    for name, e_mod, nu, rho in [("al_oxide", 380e9, 0.23, 4000), ("cast_iron", 100e9, 0.25, 7000)]:
        r, v = 2.5e-3, 3.9
        _, _, tc = hertz(sphere_mass(rho, r), r, e_mod / (1 - nu ** 2), v)
        species = {"name": name, "density": rho, "youngs_modulus": e_mod, "poisson_ratio": nu}
        inputs = [0.1, 0.3, 0.5, 0.7, 0.9, 1.0]
        outputs = []
        for e_in in inputs:
            case = wall_case(base, species, r, v, e_in, tc / 500, 1.5 * tc)
            outputs.append(impact(ctx, case, f"t3_{name}_{e_in}", wall=True)[3])
            ctx.expect(f"T3 {name}: e out for e in = {e_in}", outputs[-1], e_in, abs_tol=0.005,
                       source="Chung & Ooi 2011 test 3")
        axes[0][1].plot(inputs, outputs, "o-", label=name)
    axes[0][1].plot([0, 1], [0, 1], "k--", label="output = input")
    axes[0][1].set_xlabel("input restitution")
    axes[0][1].set_ylabel("measured restitution")
    axes[0][1].legend()
