"""Haff's law for the homogeneous cooling of a granular gas (validation/REFERENCES.md 3; harness.haff_cooling):
2,000 spheres, e = 0.9, up to t = 1.5 tau, the temperature predicted from the input restitution. The fast
variant (haff_cooling_fast: 1,000 spheres, e = 0.8, up to tau) runs in CI."""
import harness

TIER = "long"  # 2,000 particles with short contacts, 300,000 steps: about 3 minutes
TITLE = "Haff's law, homogeneous cooling"


def run(ctx):
    case = harness.load_case("haff_cooling.yaml")
    # Tolerance 6%. T is a mean over N particles: its statistical noise is sqrt(2/(3N)) = 1.8% for N = 2000
    # (3 sigma: 5.5%). Haff assumes instantaneous collisions, while a contact here lasts w0 t_c = 1% of the
    # mean free time (measured: with w0 t_c = 5% the gas cools 4.7% slower). The prediction uses the input e:
    # the integrator's error in e at the default step t_c/50 is 0.04% here (a binary collision gives
    # e = 0.89968), which moves tau by 0.3%: inside the budget, so it is not corrected for.
    t, ratio, tau = harness.haff_cooling(ctx, case, "haff", [0.5, 1.0, 1.5], 0.06, "noise 5.5%, w0 t_c = 1%")
    harness.plot_haff(ctx, t, ratio, tau)
