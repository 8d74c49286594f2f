"""The stability envelope: binary collisions at the extremes of the parameters (restitution near 0 and 1,
stiffness over six orders of magnitude, size ratio 1:100, density ratio 1:1000, impact speeds far above the
design speed). Each extreme must either run correctly (restitution and contact duration within tolerance
of the analytic linear spring-dashpot values) or stop with a clear message (exit code 1 and a sentence that
names the particle); a non-finite or silently wrong result fails. Writes results/stability_envelope.md."""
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


def run(ctx):
    rows = []
    measured_e = []  # (label, measured, expected) for the figure
    m = 2500 * 4 / 3 * math.pi * 0.5e-3 ** 3
    tc_of_k = lambda k, mred: math.pi / math.sqrt(k / mred)  # elastic, for the stiffness sweep
    scenarios = [
        ("restitution 0.01", collision_case(0.01, 1e-4, 0.5e-3, 0.5e-3, 2500, 2500, 0.2), 0.01, 1e-4),
        ("restitution 0.9999", collision_case(0.9999, 1e-4, 0.5e-3, 0.5e-3, 2500, 2500, 0.2), 0.9999, 1e-4),
        ("size ratio 1:100", collision_case(0.8, 1e-4, 0.05e-3, 5e-3, 2500, 2500, 0.2), 0.8, 1e-4),
        ("density ratio 1:1000", collision_case(0.8, 1e-4, 0.5e-3, 0.5e-3, 2.5, 2500, 0.2), 0.8, 1e-4),
    ]
    for k in [1e1, 1e3, 1e5, 1e7]:
        law = {"type": "linear_spring_dashpot", "stiffness": k}
        tc = tc_of_k(k, m / 2)
        scenarios.append((f"stiffness {k:g} N/m (default step)",
                          collision_case(1, tc, 0.5e-3, 0.5e-3, 2500, 2500, 0.01, law=law), 1.0, tc))
    # Speeds far above the design speed: the default step of a Hertz contact is set for 1 m/s. (The elastic
    # duration only sets the end time here: with damping the contact lasts longer.)
    estar = 1e9 / (2 * (1 - 0.3 ** 2))
    for v in [1, 100, 1000]:
        law = {"type": "hertz", "restitution": 0.8, "design_speed": 1}
        tc = 2.868 * ((m / 2) ** 2 / (0.25e-3 * estar ** 2 * v)) ** 0.2
        scenarios.append((f"Hertz impact at {v} m/s (design 1 m/s)",
                          collision_case(0.8, tc, 0.5e-3, 0.5e-3, 2500, 2500, v, law=law), 0.8, None))
    # A linear contact far too soft for the impact speed: particles would pass through each other.
    scenarios.append(("linear contact too soft for 50 m/s", collision_case(0.8, 1e-4, 0.5e-3, 0.5e-3, 2500, 2500, 50), None, None))

    for label, case, e_expected, tc_expected in scenarios:
        path = ctx.workdir / (label.replace(" ", "_").replace(":", "_").replace("/", "_") + ".yaml")
        path.write_text(yaml.safe_dump(case, sort_keys=False))
        out = path.with_suffix("")
        proc = subprocess.run([str(ctx.dpmapp), "run", str(path), "-o", str(out), "--overwrite"],
                              capture_output=True, text=True, timeout=600)
        if proc.returncode == 1:
            message = proc.stderr.strip().splitlines()[-1]
            clear = "particle" in message and "nan" not in message.lower()
            rows.append((label, "stops with a message", message[:160]))
            ctx.expect(f"{label}: stops with a clear message", 1.0 if clear else 0.0, 1.0, abs_tol=0, source="envelope")
            continue
        if proc.returncode != 0:
            rows.append((label, f"exit {proc.returncode}", proc.stderr.strip()[:160]))
            ctx.expect(f"{label}: runs or stops cleanly", 0.0, 1.0, abs_tol=0, source="envelope")
            continue
        tr = harness.split_by_id(harness.read_csv(out / "trace.csv"))
        a, b = tr[0], tr[1]
        finite = all(math.isfinite(x) for x in a["vx"] + b["vx"])
        e = -(b["vx"][-1] - a["vx"][-1]) / (b["vx"][0] - a["vx"][0])
        overlap = [a["radius"][k] + b["radius"][k] - (b["x"][k] - a["x"][k]) for k in range(len(a["time"]))]
        crossings = harness.overlap_crossings(a["time"], overlap)
        tc = crossings[1] - crossings[0] if len(crossings) >= 2 else float("nan")
        detail = f"e = {e:.4f}" + (f", t_c = {tc:.4g} s" if math.isfinite(tc) else "")
        rows.append((label, "runs", detail))
        if e_expected is not None:
            measured_e.append((label, e, e_expected))
        ctx.expect(f"{label}: finite", 1.0 if finite else 0.0, 1.0, abs_tol=0, source="envelope")
        if e_expected is None:
            ctx.expect(f"{label}: must not run to the end", 0.0, 1.0, abs_tol=0, source="envelope")
            continue
        # At the default step (t_c/50) the restitution error of the linear law is below 1% (linear_restitution);
        # near e = 0 that is an absolute 0.01; Hertz at 1000x the design kinetic energy is allowed 2%.
        tolerance = 0.02 if "Hertz" in label else 0.01
        ctx.expect(f"{label}: restitution", e, e_expected, abs_tol=tolerance, source="analytic")
        if tc_expected:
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
