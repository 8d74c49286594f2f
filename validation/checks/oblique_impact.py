"""Oblique impact of a sphere on a rigid wall, Chung & Ooi (2011) test 4: aluminium oxide, R = 2.5 mm,
3.9 m/s, mu = 0.092, e = 0.98, Hertz + Mindlin. Above the sliding transition (tan(theta) > 7/2 mu (1+e))
the sphere slides through the whole impact and rigid-body theory gives v_t' = v_t - mu (1+e) v_n and
w' = 5/2 mu (1+e) v_n / R (validation/REFERENCES.md 1; Maw, Barber & Fawcett; Kharaz et al. 2001)."""
import math

import harness

TIER = "fast"
TITLE = "oblique impact on a wall (Chung & Ooi test 4)"
R, V, MU, E = 2.5e-3, 3.9, 0.092, 0.98


def run(ctx):
    species = {"name": "al_oxide", "density": 4000, "youngs_modulus": 380e9, "poisson_ratio": 0.23}
    m = 4000 * 4 / 3 * math.pi * R ** 3
    estar = 380e9 / (1 - 0.23 ** 2)
    tc = 2.868 * (m ** 2 / (R * estar ** 2 * V)) ** 0.2
    transition = math.degrees(math.atan(3.5 * MU * (1 + E)))
    angles = [40, 50, 60, 70, 80]
    measured_vt, predicted_vt, measured_w, predicted_w = [], [], [], []
    for theta in angles:
        vn, vt = V * math.cos(math.radians(theta)), V * math.sin(math.radians(theta))
        case = {
            "simulation": {"end_time": 1.5 * tc, "time_step": tc / 500,
                           "domain": {"min": [-R, -1, -1], "max": [1, 1, 1]}},
            "species": [species, {"name": "wall", "density": 1, "rigid": True}],
            "contact_laws": [{"normal": {"type": "hertz", "restitution": E, "design_speed": V},
                              "tangential": {"type": "mindlin", "friction": MU}}],
            "particles": [{"type": "particle", "species": "al_oxide", "radius": R, "position": [R * 1.00001, 0, 0],
                           "velocity": [-vn, vt, 0]}],
            "walls": [{"type": "plane", "species": "wall", "point": [0, 0, 0], "normal": [1, 0, 0]}],
            "outputs": [{"type": "particle_trace", "every_steps": 10}],
        }
        tr = harness.split_by_id(harness.read_csv(ctx.case(case, f"theta_{theta}") / "trace.csv"))[0]
        # The prediction uses the input restitution E, not the measured one: a wrong normal restitution must show
        # here too. Tsuji's fitted damping gives |e_out - e_in| < 5e-4 (hertz_chung_ooi) and 6.4e-4 here (a wall,
        # m* = m); that moves v_t' by mu * 6.4e-4 * v_n < 2.5e-4 m/s (0.01%): far inside the tolerances below.
        # The normal restitution itself is held to 2e-3, three times that residual.
        en = tr["vx"][-1] / vn
        ctx.expect(f"theta {theta} deg: normal restitution", en, E, abs_tol=2e-3,
                   source="input e (Tsuji 1992 damping)")
        vt_after, w_after = tr["vy"][-1], abs(tr["wz"][-1])
        measured_vt.append(vt_after / V)
        measured_w.append(w_after * R / V)
        predicted_vt.append((vt - MU * (1 + E) * vn) / V)
        predicted_w.append(2.5 * MU * (1 + E) * vn / V)
        # Mindlin's stick phase at the start of contact is short above the transition; 1% on the tangential
        # velocity and 2% on the spin bound it (a wrong torque sign or lever arm is off by far more).
        ctx.expect(f"theta {theta} deg: tangential velocity after [m/s]", vt_after, predicted_vt[-1] * V, rel_tol=0.01,
                   source="rigid-body sliding impact")
        ctx.expect(f"theta {theta} deg: angular velocity after [rad/s]", w_after, predicted_w[-1] * V / R,
                   rel_tol=0.02, source="rigid-body sliding impact")
    axes = ctx.new_figure(1, 2, size=(10, 4))
    axes[0][0].plot(angles, measured_vt, "o", label="dpmapp")
    axes[0][0].plot(angles, predicted_vt, "k-", label="sliding theory")
    axes[0][1].plot(angles, measured_w, "o", label="dpmapp")
    axes[0][1].plot(angles, predicted_w, "k-", label="sliding theory")
    for ax, label in [(axes[0][0], "v_t' / v"), (axes[0][1], "w' R / v")]:
        ax.axvline(transition, ls=":", color="gray", label="sliding transition")
        ax.set_xlabel("incidence angle from the normal [deg]")
        ax.set_ylabel(label)
        ax.legend()
