"""Single spheres on a floor against rigid-body mechanics (validation/REFERENCES.md 2): apex heights of a
bouncing ball, rolling and sliding on an incline (gravity tilted), and rolling resistance."""
import math

import harness

TIER = "fast"
TITLE = "bouncing ball, incline, rolling resistance"
G = 9.81
R = 1e-3


def trace_of(ctx, case, label):
    return harness.split_by_id(harness.read_csv(ctx.case(case, label) / "trace.csv"))[0]


def slope(t, y, t0, t1):
    """Least-squares slope of y(t) over [t0, t1]."""
    pts = [(a, b) for a, b in zip(t, y) if t0 <= a <= t1]
    n = len(pts)
    mt = sum(a for a, _ in pts) / n
    my = sum(b for _, b in pts) / n
    return sum((a - mt) * (b - my) for a, b in pts) / sum((a - mt) ** 2 for a, _ in pts)


def tilted(angle_deg):
    a = math.radians(angle_deg)
    return [G * math.sin(a), 0, -G * math.cos(a)]


def run(ctx):
    base = harness.load_case("single_sphere_on_floor.yaml")
    axes = ctx.new_figure(1, 3, size=(14, 4))

    # Bouncing ball: n-th apex h_n = e^(2n) h0 (e = 0.9, released with its bottom 50 mm above the floor).
    # The contact lasts 1e-4 s against 0.2 s of flight, so gravity during contact changes e by ~1e-4;
    # 0.5% on h_n (n <= 4) is the error of e at t_c/50 (see linear_restitution) compounded over 8 contacts.
    e, h0 = 0.9, 0.05
    case = harness.variant(base, **{
        "simulation.end_time": 0.8, "contact_laws.0.normal.restitution": e,
        "particles.0.position": [0, 0, h0 + R]})
    del case["contact_laws"][0]["tangential"]
    tr = trace_of(ctx, case, "bouncing")
    z = [zz - R for zz in tr["z"]]
    apexes = [z[k] for k in range(1, len(z) - 1) if z[k - 1] < z[k] >= z[k + 1] and z[k] > 1e-4]
    for n in range(1, 5):
        ctx.expect(f"bouncing: apex {n} [m]", apexes[n - 1], e ** (2 * n) * h0, rel_tol=5e-3,
                   source="h_n = e^(2n) h0")
    axes[0][0].plot(tr["time"], [1e3 * x for x in z])
    axes[0][0].plot([0.1 * i for i in range(9)], [1e3 * h0] * 9, alpha=0)
    for n in range(1, 5):
        axes[0][0].axhline(1e3 * e ** (2 * n) * h0, ls="--", lw=0.6, color="k")
    axes[0][0].set_xlabel("t [s]")
    axes[0][0].set_ylabel("height of the sphere's bottom [mm]")
    axes[0][0].set_title("bouncing ball, dashed: e^(2n) h0")

    # Incline (gravity tilted by theta): rolls without slip when tan(theta) <= 7/2 mu with a = 5/7 g sin(theta);
    # slides otherwise with a = g (sin - mu cos) and angular acceleration 5/2 mu g cos / R. The accelerations
    # are fitted over 0.05-0.2 s, after the sphere has settled; 1% covers the settling transient.
    for theta, mu in [(10, 0.5), (20, 0.5), (60, 0.3)]:
        case = harness.variant(base, **{"simulation.gravity": tilted(theta),
                                        "contact_laws.0.tangential.friction": mu})
        tr = trace_of(ctx, case, f"incline_{theta}")
        a = slope(tr["time"], tr["vx"], 0.05, 0.2)
        s, c = math.sin(math.radians(theta)), math.cos(math.radians(theta))
        if math.tan(math.radians(theta)) <= 3.5 * mu:
            ctx.expect(f"incline {theta} deg, mu {mu}: rolling acceleration [m/s^2]", a, 5 / 7 * G * s, rel_tol=0.01,
                       source="rigid body, rolling")
        else:
            ctx.expect(f"incline {theta} deg, mu {mu}: sliding acceleration [m/s^2]", a, G * (s - mu * c), rel_tol=0.01,
                       source="rigid body, sliding")
            alpha = slope(tr["time"], tr["wy"], 0.05, 0.2)
            ctx.expect(f"incline {theta} deg, mu {mu}: angular acceleration [1/s^2]", alpha, 2.5 * mu * G * c / R,
                       rel_tol=0.01, source="rigid body, sliding")
        axes[0][1].plot(tr["time"], tr["vx"], label=f"{theta} deg, mu {mu}")
    axes[0][1].set_xlabel("t [s]")
    axes[0][1].set_ylabel("v along the slope [m/s]")
    axes[0][1].legend()

    # Constant-torque rolling resistance: a sphere rolling on a flat floor decelerates at 5/7 mu_r g.
    mu_r, v0 = 0.1, 0.5
    case = harness.variant(base, **{"simulation.end_time": 0.5, "particles.0.velocity": [v0, 0, 0]})
    case["particles"][0]["angular_velocity"] = [0, v0 / R, 0]
    case["contact_laws"][0]["rolling"] = {"type": "constant_torque", "friction": mu_r}
    tr = trace_of(ctx, case, "rolling_constant_torque")
    a = slope(tr["time"], tr["vx"], 0.05, 0.5)
    ctx.expect("constant torque mu_r = 0.1: deceleration [m/s^2]", -a, 5 / 7 * mu_r * G, rel_tol=0.01,
               source="REFERENCES.md 2")
    axes[0][2].plot(tr["time"], tr["vx"], label="constant torque, flat")

    # Spring-dashpot-slider rolling resistance holds a sphere on a slope while tan(theta) <= mu_r and lets it
    # roll beyond (friction mu = 1 keeps it from sliding). Held: it moves less than 1% of its radius in 0.2 s;
    # released: it moves more than one radius.
    for theta, held in [(math.degrees(math.atan(0.5 * mu_r)), True), (math.degrees(math.atan(2 * mu_r)), False)]:
        case = harness.variant(base, **{"simulation.gravity": tilted(theta), "contact_laws.0.tangential.friction": 1.0})
        case["contact_laws"][0]["rolling"] = {"type": "spring_dashpot_slider", "stiffness": 3100, "damping": 0.05,
                                              "friction": mu_r}
        tr = trace_of(ctx, case, f"rolling_slider_{theta:.1f}")
        moved = tr["x"][-1] - tr["x"][0]
        label = f"slider, tan = {math.tan(math.radians(theta)):.2f}"
        if held:
            ctx.expect(f"{label} <= mu_r: displacement / R", abs(moved) / R, 0.0, abs_tol=0.01, source="REFERENCES.md 2")
        else:
            ctx.expect(f"{label} > mu_r: rolls (displacement / R > 1)", min(moved / R, 1.0), 1.0, abs_tol=1e-12,
                       source="REFERENCES.md 2")
        axes[0][2].plot(tr["time"], tr["vx"], label=label)
    axes[0][2].set_xlabel("t [s]")
    axes[0][2].set_ylabel("v [m/s]")
    axes[0][2].legend()
