"""Haff's law, the fast variant run in CI (ctest validation_fast): the only many-particle analytic check.
The gas of cases/haff_cooling.yaml with 1,000 spheres at the same solid fraction 0.1 and e = 0.8, so that
one cooling time tau (1 - e^2 = 0.36 instead of 0.19) takes about 80,000 steps instead of 160,000. The
temperature is predicted from the input restitution (harness.haff_cooling; Haff 1983, J. Fluid Mech. 134, 401)."""
import math

import harness

TIER = "fast"  # 1,000 particles, about 85,000 steps
TITLE = "Haff's law, homogeneous cooling (fast: 1,000 spheres, e = 0.8)"

N, D, NU = 1000, 1e-3, 0.1


def run(ctx):
    base = harness.load_case("haff_cooling.yaml")
    side = (N * math.pi / 6 * D ** 3 / NU) ** (1 / 3)  # 17.37 mm: the long case's solid fraction
    box = {"min": [0, 0, 0], "max": [side] * 3}
    case = harness.variant(base, **{
        "simulation.domain": box,
        # tau = 6 / ((1 - e^2) w0) = 16.4 ms for T0 = m/3 (components uniform in [-1, 1] m/s); T0 is random,
        # so the run goes 10% further (the check fails if it ends before tau).
        "simulation.end_time": 0.018,
        "contact_laws.0.normal.restitution": 0.8,
        "particles.0.count": N,
        "particles.0.region": box,
    })
    # Tolerance 6%, as for the long check, and the same contact duration (w0 t_c = 1%: the finite contacts
    # slow the cooling by about 1%). The noise is larger: sqrt(2/(3N)) = 2.6% for N = 1000, but by t = tau every
    # particle has had about 12 collisions (w0 tau ln 2), enough to relax the uniform initial velocities
    # towards the homogeneous cooling state. Measured at t = tau for seeds 3 (the case's), 1 and 5: +4.0%,
    # -0.5%, +3.0% (a 2% spread around the +1-2% that the finite contacts give): 6% leaves 2% margin. At e = 0.8
    # the Sonine correction to Haff's cooling rate is below 1% (Brilliantov & Poeschel 2004, ch. 7), and the
    # integrator's error in e at t_c/50 moves tau by less than 0.5% (linear_restitution).
    t, ratio, tau = harness.haff_cooling(ctx, case, "haff_fast", [0.5, 1.0], 0.06, "noise, w0 t_c = 1%, Sonine < 1%")
    harness.plot_haff(ctx, t, ratio, tau)
