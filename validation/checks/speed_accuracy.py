"""Speed against accuracy in the time step, dt = t_c/5 ... t_c/200 (BENCH.md material: kn = 2500 N/m,
gn = 5.73e-3 kg/s, e = 0.80, t_c = 5.10e-5 s): the error of a binary collision in restitution, contact duration
and (for the elastic law) energy, and the cost of the benchmark gas B1 (8,000 particles) per simulated
millisecond. Writes the table into results/summary.md."""
import math

import harness

TIER = "long"
TITLE = "speed against accuracy: the time step"
FRACTIONS = [5, 10, 20, 50, 100, 200]
M = 2500 * 4 / 3 * math.pi * 0.5e-3 ** 3
KN, GN = 2500.0, 5.73e-3


def analytic(gn):
    mred = M / 2
    eta = gn / (2 * mred)
    tc = math.pi / math.sqrt(KN / mred - eta ** 2)
    return math.exp(-eta * tc), tc


def collision(ctx, gn, fraction):
    e_exact, tc = analytic(gn)
    case = {
        "simulation": {"end_time": 3 * tc, "time_step": tc / fraction, "allow_unsafe_time_step": True,
                       "domain": {"min": [-0.01, -0.01, -0.01], "max": [0.01, 0.01, 0.01]}},
        "species": [{"name": "grain", "density": 2500}],
        "contact_laws": [{"normal": {"type": "linear_spring_dashpot", "stiffness": KN, "damping": gn}}],
        "particles": [
            {"type": "particle", "species": "grain", "radius": 0.5e-3, "position": [-0.50001e-3, 0, 0], "velocity": [0.05, 0, 0]},
            {"type": "particle", "species": "grain", "radius": 0.5e-3, "position": [0.50001e-3, 0, 0], "velocity": [-0.05, 0, 0]}],
        "outputs": [{"type": "particle_trace", "every_steps": 1}],
    }
    tr = harness.split_by_id(harness.read_csv(ctx.case(case, f"collision_gn{gn}_f{fraction}") / "trace.csv"))
    a, b = tr[0], tr[1]
    e = -(b["vx"][-1] - a["vx"][-1]) / (b["vx"][0] - a["vx"][0])
    overlap = [a["radius"][k] + b["radius"][k] - (b["x"][k] - a["x"][k]) for k in range(len(a["time"]))]
    crossings = harness.overlap_crossings(a["time"], overlap)
    measured_tc = crossings[1] - crossings[0]
    return abs(e - e_exact) / e_exact, abs(measured_tc - tc) / tc, abs(e ** 2 - e_exact ** 2)


def gas_cost(ctx, fraction):
    _, tc = analytic(GN)
    case = harness.load_case("../../cases/bench_b1.yaml")
    case = harness.variant(case, **{"simulation.time_step": tc / fraction, "simulation.allow_unsafe_time_step": True,
                                    "simulation.end_time": 1e-3})
    case["stages"] = [{"type": "final_state"}]
    before = ctx.wall_seconds
    out = ctx.case(case, f"b1_f{fraction}")
    return ctx.wall_seconds - before, harness.read_csv_json(out / "final_state.json")["translational_energy"]


def run(ctx):
    rows = []
    for f in FRACTIONS:
        e_err, tc_err, _ = collision(ctx, GN, f)
        _, _, energy_err = collision(ctx, 0.0, f)
        seconds, energy = gas_cost(ctx, f)
        rows.append((f, e_err, tc_err, energy_err, seconds, energy))
    reference_energy = rows[-1][5]
    table = ["| dt | error in e | error in t_c | energy error (elastic) | B1 wall time per simulated ms [s] | "
             "B1 KE after 1 ms vs dt = t_c/200 |", "|---|---|---|---|---|---|"]
    for f, e_err, tc_err, energy_err, seconds, energy in rows:
        table.append(f"| t_c/{f} | {100 * e_err:.3g}% | {100 * tc_err:.3g}% | {100 * energy_err:.3g}% | {seconds:.3g} | "
                     f"{100 * (energy / reference_energy - 1):+.3g}% |")
    ctx.markdown = "\n".join(table)
    print("\n".join("    " + line for line in table))
    # What the table must show: at the default t_c/50 the collision errors are below 1%, and cost grows
    # with the number of steps (t_c/200 costs at least twice t_c/50).
    ctx.expect("error in e at t_c/50", rows[3][1], 0.0, abs_tol=0.01, source="design step")
    ctx.expect("error in t_c at t_c/50", rows[3][2], 0.0, abs_tol=0.01, source="design step")
    ctx.expect("cost(t_c/200) / cost(t_c/50) >= 2", min(rows[5][4] / rows[3][4], 2.0), 2.0, abs_tol=1e-12,
               source="cost per simulated time")
    axes = ctx.new_figure(1, 2, size=(11, 4))
    axes[0][0].loglog(FRACTIONS, [r[1] for r in rows], "o-", label="restitution")
    axes[0][0].loglog(FRACTIONS, [r[2] for r in rows], "s-", label="contact duration")
    axes[0][0].loglog(FRACTIONS, [max(r[3], 1e-16) for r in rows], "^-", label="energy (elastic)")
    axes[0][0].set_xlabel("t_c / dt")
    axes[0][0].set_ylabel("relative error")
    axes[0][0].legend()
    axes[0][1].loglog(FRACTIONS, [r[4] for r in rows], "o-")
    axes[0][1].set_xlabel("t_c / dt")
    axes[0][1].set_ylabel("B1 (8,000 particles): wall seconds per simulated ms")
