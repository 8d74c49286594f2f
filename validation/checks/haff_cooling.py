"""Haff's law for the homogeneous cooling of a granular gas (validation/REFERENCES.md 3):
T(t) = T0 / (1 + t/tau)^2, tau = 6 / ((1 - e^2) w0), w0 = 24 nu g0 sqrt(T0/m) / (sqrt(pi) d),
g0 = (1 - nu/2) / (1 - nu)^3 (Carnahan-Starling)."""
import math

import harness

TIER = "long"  # 2,000 particles with short contacts: about 3 minutes
TITLE = "Haff's law, homogeneous cooling"


def effective_restitution(ctx, gas):
    """Restitution of a head-on collision at 1 m/s with the gas's contact law and time step."""
    import copy
    case = copy.deepcopy(gas)
    case["boundaries"] = []
    case["simulation"]["end_time"] = 3e-4
    case["particles"] = [
        {"type": "particle", "species": "grain", "radius": 0.5e-3, "position": [5e-3, 5e-3, 5e-3], "velocity": [0.5, 0, 0]},
        {"type": "particle", "species": "grain", "radius": 0.5e-3, "position": [6.0001e-3, 5e-3, 5e-3], "velocity": [-0.5, 0, 0]}]
    case["outputs"] = [{"type": "particle_trace", "every_steps": 1}]
    tr = harness.split_by_id(harness.read_csv(ctx.case(case, "binary") / "trace.csv"))
    return -(tr[1]["vx"][-1] - tr[0]["vx"][-1]) / (tr[1]["vx"][0] - tr[0]["vx"][0])


def run(ctx):
    case = harness.load_case("haff_cooling.yaml")
    e_input, d, n, side = 0.9, 1e-3, 2000, 21.88e-3
    m = 2500 * math.pi / 6 * d ** 3
    nu = n * math.pi / 6 * d ** 3 / side ** 3
    g0 = (1 - nu / 2) / (1 - nu) ** 3
    series = harness.read_csv(ctx.case(case, "haff") / "energy.csv")
    t = series["time"]
    temperature = [2 * k / (3 * n) for k in series["translational_energy"]]  # T = (m/3) <v'^2>
    t0 = temperature[0]
    w0 = 24 * nu * g0 * math.sqrt(t0 / m) / (math.sqrt(math.pi) * d)
    # Haff's tau depends on 1 - e^2, which magnifies the integrator's small error in e (0.2-0.4% at the
    # default step t_c/50, see linear_restitution) tenfold at e = 0.9. The check separates the two: it measures
    # the restitution that a binary collision really has with the same law and step, and predicts with that.
    e = effective_restitution(ctx, case)
    tau = 6 / ((1 - e ** 2) * w0)
    print(f"    nu = {nu:.4f}, g0 = {g0:.4f}, w0 = {w0:.1f} 1/s, e = {e:.5f} (input {e_input}), tau = {tau * 1e3:.2f} ms")
    ctx.expect("binary-collision restitution at the case's step", e, e_input, abs_tol=0.01,
               source="input restitution")
    # T is a mean over N particles, so its statistical noise is sqrt(2/(3N)) = 1.8% for N = 2000 (3 sigma:
    # 5.5%); and Haff assumes instantaneous collisions, while a contact here lasts w0 t_c = 1% of the mean
    # free time (measured: with w0 t_c = 5% the gas cools 4.7% slower). Tolerance 6%, up to t = 1.5 tau.
    for factor in [0.5, 1.0, 1.5]:
        k = min(range(len(t)), key=lambda i: abs(t[i] - factor * tau))
        ctx.expect(f"T/T0 at t = {factor} tau", temperature[k] / t0, 1 / (1 + t[k] / tau) ** 2, rel_tol=0.06,
                   source="Haff 1983 with Carnahan-Starling g0")
    axes = ctx.new_figure()
    ax = axes[0][0]
    ax.plot([x / tau for x in t], [x / t0 for x in temperature], label="dpmapp")
    ax.plot([x / tau for x in t], [1 / (1 + x / tau) ** 2 for x in t], "k--", label="Haff's law")
    ax.set_xlabel("t / tau")
    ax.set_ylabel("T / T0")
    ax.set_yscale("log")
    ax.legend()
