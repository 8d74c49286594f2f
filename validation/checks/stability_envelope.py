"""The stability envelope: binary collisions at the extremes of the parameters (restitution near 0 and 1,
stiffness over six orders of magnitude, size ratio 1:100, density ratio 1:1000, impact speeds far above the
design speed). Each extreme is declared RUN (it must run to the end with the restitution and contact
duration of the analytic linear spring-dashpot or Hertz values, relative tolerances) or STOP (it must stop
with exit code 1 and a sentence that names the particle); the other outcome, a non-finite or a silently
wrong result fails. Writes results/stability_envelope.md."""
import math
import subprocess

import harness
import yaml

TIER = "fast"
TITLE = "stability envelope at the extremes"


def collision_case(e, tc, r1, r2, rho1, rho2, v, law=None, time_step=None):
    """Two spheres approaching at relative speed v; `tc` is the expected contact duration (sets the end time)."""
    gap = 1e-4 * min(r1, r2)
    normal = law or {"type": "linear_spring_dashpot", "restitution": e, "contact_duration": tc}
    sim = {"end_time": 4 * gap / v + 3 * tc,
           "domain": {"min": [-(2 * r1 + 1), -(2 * r2 + 1), -(2 * r2 + 1)], "max": [2 * r2 + 1, 2 * r2 + 1, 2 * r2 + 1]}}
    if time_step:
        sim["time_step"] = time_step
    return {
        "simulation": sim,
        "species": [{"name": "a", "density": rho1, "youngs_modulus": 1e9}, {"name": "b", "density": rho2, "youngs_modulus": 1e9}],
        "contact_laws": [{"normal": normal}],
        "particles": [
            {"type": "particle", "species": "a", "radius": r1, "position": [-r1 - gap, 0, 0], "velocity": [v / 2, 0, 0]},
            {"type": "particle", "species": "b", "radius": r2, "position": [r2 + gap, 0, 0], "velocity": [-v / 2, 0, 0]}],
        "outputs": [{"type": "particle_trace", "every_steps": 1}],
    }


# What each extreme must do. RUN: the collision runs to the end and matches the analytic restitution (and,
# for the linear law, contact duration) within the relative tolerance; STOP: the run stops with exit code 1
# and a message that names the particle. A run that stops where it must run, or runs where it must stop, fails.
RUN, STOP = "run", "stop"


def run(ctx):
    rows = []
    measured_e = []  # (label, measured, expected) for the figure
    m = 2500 * 4 / 3 * math.pi * 0.5e-3 ** 3
    tc_of_k = lambda k, mred: math.pi / math.sqrt(k / mred)  # elastic, for the stiffness sweep
    # Restitution tolerances, relative, and why (all at the default step, t_c/50 or finer for strong damping):
    # - e in the middle (0.8): the linear law's error is first order in dt, 0.44% relative at t_c/50
    #   (linear_restitution); 1%. (Measured: 0.76% for the 1:100 pair, 0.16% for the 1:1000 densities.)
    # - e -> 1 (0.9999 and the elastic stiffness sweep): what is left is the energy error of the force jump at
    #   first contact, 2e-5 of the energy at t_c/50 (speed_accuracy), i.e. 1e-5 in e; 2e-5 relative.
    #   (Measured: 8e-6 at e = 0.9999, at most 1.3e-5 over the stiffness sweep.)
    #   (A relative tolerance on e itself, like 1%, would let e = 0.99 pass for 0.9999.)
    # - e -> 0 (0.01): e itself is exp(-eta t_c), so its relative error is the absolute error of the
    #   dissipation exponent eta t_c = 4.6, a 1.5% step error of which is 7% in e; compared as ln(e), 3%.
    # - Hertz (Tsuji damping): at the design speed and a fine step |e_out - e_in| < 5e-4 (hertz_chung_ooi), at
    #   the default step 0.18% (measured here, 1 m/s); at 100x the design
    #   speed the contact lasts 100^(1/5) = 2.5x less, so the default step is t_c/20 of the real contact: 1%
    #   (the linear law at t_c/20 is off by 1.85%, speed_accuracy; Hertz has no force jump at first contact).
    mid, near_one, hertz = 0.01, 2e-5, 0.01
    scenarios = [  # label, case, expected outcome, e, t_c, relative tolerance on e, compare ln(e)
        ("restitution 0.01", collision_case(0.01, 1e-4, 0.5e-3, 0.5e-3, 2500, 2500, 0.2), RUN, 0.01, 1e-4, 0.03, True),
        ("restitution 0.9999", collision_case(0.9999, 1e-4, 0.5e-3, 0.5e-3, 2500, 2500, 0.2), RUN, 0.9999, 1e-4,
         near_one, False),
        ("size ratio 1:100", collision_case(0.8, 1e-4, 0.05e-3, 5e-3, 2500, 2500, 0.2), RUN, 0.8, 1e-4, mid, False),
        ("density ratio 1:1000", collision_case(0.8, 1e-4, 0.5e-3, 0.5e-3, 2.5, 2500, 0.2), RUN, 0.8, 1e-4, mid, False),
    ]
    for k in [1e1, 1e3, 1e5, 1e7]:
        law = {"type": "linear_spring_dashpot", "stiffness": k}
        tc = tc_of_k(k, m / 2)
        scenarios.append((f"stiffness {k:g} N/m (default step)",
                          collision_case(1, tc, 0.5e-3, 0.5e-3, 2500, 2500, 0.01, law=law), RUN, 1.0, tc, near_one, False))
    # Speeds far above the design speed: the default step of a Hertz contact is set for 1 m/s. (The elastic
    # duration only sets the end time here: with damping the contact lasts longer.) At 1000 m/s the particles
    # move 64% of a radius into each other in the first step: the run must stop, not report a collision.
    estar = 1e9 / (2 * (1 - 0.3 ** 2))
    for v, outcome in [(1, RUN), (100, RUN), (1000, STOP)]:
        law = {"type": "hertz", "restitution": 0.8, "design_speed": 1}
        tc = 2.868 * ((m / 2) ** 2 / (0.25e-3 * estar ** 2 * v)) ** 0.2
        scenarios.append((f"Hertz impact at {v} m/s (design 1 m/s)",
                          collision_case(0.8, tc, 0.5e-3, 0.5e-3, 2500, 2500, v, law=law), outcome, 0.8, None,
                          hertz, False))
    # A linear contact far too soft for the impact speed: particles would pass through each other.
    scenarios.append(("linear contact too soft for 50 m/s", collision_case(0.8, 1e-4, 0.5e-3, 0.5e-3, 2500, 2500, 50),
                      STOP, None, None, None, False))

    for label, case, outcome, e_expected, tc_expected, e_tol, log_e in scenarios:
        path = ctx.workdir / (label.replace(" ", "_").replace(":", "_").replace("/", "_") + ".yaml")
        path.write_text(yaml.safe_dump(case, sort_keys=False))
        out = path.with_suffix("")
        proc = subprocess.run([str(ctx.dpmapp), "run", str(path), "-o", str(out), "--overwrite"],
                              capture_output=True, text=True, timeout=600)
        if proc.returncode == 1:
            message = proc.stderr.strip().splitlines()[-1]
            clear = "particle" in message and "nan" not in message.lower()
            rows.append((label, f"stops with a message (must {outcome})", message[:160]))
            ctx.expect(f"{label}: must {outcome}; stopped", 1.0 if outcome == STOP else 0.0, 1.0, abs_tol=0,
                       source="envelope")
            ctx.expect(f"{label}: the stop names the particle", 1.0 if clear else 0.0, 1.0, abs_tol=0,
                       source="envelope")
            continue
        if proc.returncode != 0:
            rows.append((label, f"exit {proc.returncode} (must {outcome})", proc.stderr.strip()[:160]))
            ctx.expect(f"{label}: runs or stops with exit code 1 (exit {proc.returncode})", 0.0, 1.0, abs_tol=0,
                       source="envelope")
            continue
        tr = harness.split_by_id(harness.read_csv(out / "trace.csv"))
        a, b = tr[0], tr[1]
        finite = all(math.isfinite(x) for x in a["vx"] + b["vx"])
        e = -(b["vx"][-1] - a["vx"][-1]) / (b["vx"][0] - a["vx"][0])
        overlap = [a["radius"][k] + b["radius"][k] - (b["x"][k] - a["x"][k]) for k in range(len(a["time"]))]
        crossings = harness.overlap_crossings(a["time"], overlap)
        tc = crossings[1] - crossings[0] if len(crossings) >= 2 else float("nan")
        detail = f"e = {e:.6g}" + (f", t_c = {tc:.4g} s" if math.isfinite(tc) else "")
        rows.append((label, f"runs (must {outcome})", detail))
        ctx.expect(f"{label}: must {outcome}; ran", 1.0 if outcome == RUN else 0.0, 1.0, abs_tol=0, source="envelope")
        if outcome == STOP:
            continue
        measured_e.append((label, e, e_expected))
        ctx.expect(f"{label}: finite", 1.0 if finite else 0.0, 1.0, abs_tol=0, source="envelope")
        if log_e:
            ctx.expect(f"{label}: ln(restitution)", math.log(e) if e > 0 else float("nan"), math.log(e_expected),
                       rel_tol=e_tol, source="analytic")
        else:
            ctx.expect(f"{label}: restitution", e, e_expected, rel_tol=e_tol, source="analytic")
        if tc_expected:
            # t_c's error at t_c/50 is 0.24% (speed_accuracy); 2% also covers where the crossing is interpolated
            # between trace samples (every step, i.e. t_c/50: a fraction of the step at each end).
            ctx.expect(f"{label}: contact duration [s]", tc, tc_expected, rel_tol=0.02, source="analytic")
    axes = ctx.new_figure(size=(9, 4.5))
    ax = axes[0][0]
    labels = [x[0] for x in measured_e]
    ax.bar(range(len(labels)), [x[1] - x[2] for x in measured_e])
    ax.axhline(0, color="k", lw=0.8)
    ax.set_xticks(range(len(labels)))
    ax.set_xticklabels(labels, rotation=35, ha="right", fontsize=7)
    ax.set_ylabel("measured - expected restitution")
    ax.set_title("stability envelope: runs at the extremes (the too-soft contact stops, not shown)")
    lines = ["| scenario | outcome | detail |", "|---|---|---|"] + [f"| {a} | {b} | {c} |" for a, b, c in rows]
    (ctx.workdir / "table.md").write_text("\n".join(lines) + "\n")
    ctx.markdown = "\n".join(lines)
