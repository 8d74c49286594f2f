"""Haff's law for the homogeneous cooling of a granular gas (validation/REFERENCES.md 3):
T(t) = T0 / (1 + t/tau)^2, tau = 6 / ((1 - e^2) w0), w0 = 24 nu g0 sqrt(T0/m) / (sqrt(pi) d),
g0 = (1 - nu/2) / (1 - nu)^3 (Carnahan-Starling)."""
import math

import harness

TIER = "fast"
TITLE = "Haff's law, homogeneous cooling"


def run(ctx):
    case = harness.load_case("haff_cooling.yaml")
    e, d, n, side = 0.9, 1e-3, 1000, 17.37e-3
    m = 2500 * math.pi / 6 * d ** 3
    nu = n * math.pi / 6 * d ** 3 / side ** 3
    g0 = (1 - nu / 2) / (1 - nu) ** 3
    series = harness.read_csv(ctx.case(case, "haff") / "energy.csv")
    t = series["time"]
    temperature = [2 * k / (3 * n) for k in series["translational_energy"]]  # T = (m/3) <v'^2>
    t0 = temperature[0]
    w0 = 24 * nu * g0 * math.sqrt(t0 / m) / (math.sqrt(math.pi) * d)
    tau = 6 / ((1 - e ** 2) * w0)
    print(f"    nu = {nu:.4f}, g0 = {g0:.4f}, w0 = {w0:.1f} 1/s, tau = {tau * 1e3:.2f} ms")
    # Haff's law assumes a Maxwellian, uncorrelated gas; at e = 0.9 and nu = 0.1 the measured cooling
    # rate of the homogeneous state differs from it by a few percent (velocity cumulant a2 and the
    # finite contact duration), so T/T0 is compared within 5% up to t = 1.5 tau, before clustering.
    for factor in [0.5, 1.0, 1.5]:
        k = min(range(len(t)), key=lambda i: abs(t[i] - factor * tau))
        ctx.expect(f"T/T0 at t = {factor} tau", temperature[k] / t0, 1 / (1 + t[k] / tau) ** 2, rel_tol=0.05,
                   source="Haff 1983 with Carnahan-Starling g0")
    axes = ctx.new_figure()
    ax = axes[0][0]
    ax.plot([x / tau for x in t], [x / t0 for x in temperature], label="dpmapp")
    ax.plot([x / tau for x in t], [1 / (1 + x / tau) ** 2 for x in t], "k--", label="Haff's law")
    ax.set_xlabel("t / tau")
    ax.set_ylabel("T / T0")
    ax.set_yscale("log")
    ax.legend()
