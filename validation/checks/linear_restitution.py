"""Linear spring-dashpot: restitution and contact duration of a binary collision against the analytic
solution (validation/REFERENCES.md 1; e = exp(-eta t_c), t_c = pi / sqrt(w0^2 - eta^2)), for the law given as
stiffness and damping and as restitution and contact duration, and the error against the time step."""
import math

import harness

TIER = "fast"
TITLE = "linear spring-dashpot restitution and contact duration"

K, GAMMA, MRED = 2e5, 25.0, 0.5
ETA = GAMMA / (2 * MRED)
TC = math.pi / math.sqrt(K / MRED - ETA ** 2)
E = math.exp(-ETA * TC)


def measure(ctx, case, label):
    trace = harness.split_by_id(harness.read_csv(ctx.case(case, label) / "trace.csv"))
    a, b = trace[0], trace[1]
    t = a["time"]
    overlap = [a["radius"][k] + b["radius"][k] - (b["x"][k] - a["x"][k]) for k in range(len(t))]
    start, end = harness.overlap_crossings(t, overlap)[:2]
    e = -(b["vx"][-1] - a["vx"][-1]) / (b["vx"][0] - a["vx"][0])
    return e, end - start, t, overlap


def run(ctx):
    base = harness.load_case("linear_binary_collision.yaml")
    source = "REFERENCES.md 1 (analytic)"
    # At dt = t_c/200 velocity Verlet's error in e and t_c is O((dt/t_c)^2) ~ 1e-4: 0.1% is a tenth of the
    # error at t_c/50 and would catch a wrong damping term (which shifts e by percents).
    e, tc, t, overlap = measure(ctx, base, "stiffness_damping")
    ctx.expect("e (kn, gn given)", e, E, rel_tol=1e-3, source=source)
    ctx.expect("t_c (kn, gn given) [s]", tc, TC, rel_tol=1e-3, source=source)

    physical = harness.variant(base, **{"contact_laws.0.normal": {
        "type": "linear_spring_dashpot", "restitution": E, "contact_duration": TC}})
    e2, tc2, _, _ = measure(ctx, physical, "restitution_duration")
    ctx.expect("e (e, t_c given)", e2, E, rel_tol=1e-3, source=source)
    ctx.expect("t_c (e, t_c given) [s]", tc2, TC, rel_tol=1e-3, source=source)

    axes = ctx.new_figure(1, 2, size=(10, 4))
    axes[0][0].plot([1e3 * x for x in t], [1e3 * o for o in overlap])
    axes[0][0].axvspan(1e3 * (t[0] + 0.001), 1e3 * (t[0] + 0.001 + TC), alpha=0.15, label="analytic $t_c$")
    axes[0][0].set_xlabel("t [ms]")
    axes[0][0].set_ylabel("overlap [mm]")
    axes[0][0].legend()

    # Error against the time step (dt = t_c/10 ... t_c/200).
    fractions = [10, 20, 50, 100, 200]
    errors = []
    for f in fractions:
        case = harness.variant(base, **{"simulation.time_step": TC / f})
        ef, _, _, _ = measure(ctx, case, f"dt_tc_over_{f}")
        errors.append(abs(ef - E) / E)
    axes[0][1].loglog(fractions, errors, "o-", label="|e - e_exact| / e")
    axes[0][1].loglog(fractions, [errors[0] * (fractions[0] / f) ** 2 for f in fractions], "k--", label="slope -2")
    axes[0][1].set_xlabel("t_c / dt")
    axes[0][1].set_ylabel("relative error in e")
    axes[0][1].legend()
    print("    relative error in e for t_c/dt =", dict(zip(fractions, ["%.3g" % x for x in errors])))
    # The design step t_c/50 (BENCH.md) must give e within 1%; refining to t_c/200 must gain at least 10x
    # over t_c/10 (the error is first order here: the dashpot force jumps on at first contact).
    ctx.expect("relative error in e at t_c/50", errors[2], 0.0, abs_tol=0.01, source="BENCH.md design step")
    ctx.expect("error(t_c/10) / error(t_c/200) > 10", min(errors[0] / errors[4], 10.0), 10.0, abs_tol=1e-12,
               source="convergence")
