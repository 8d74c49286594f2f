"""Bidisperse particles (size ratio 1:20) poured through a conical hopper (STL mesh wall): the hierarchical
grid at work. Checks that the flow runs and conserves particles (inserted = present + removed), and reports
the cost per particle-step against the monodisperse pour and against linked cells (timed: long tier). It is a
check of the neighbour search and the bookkeeping, not of the flow: the discharge rate against Beverloo's law
is hopper_discharge (a monodisperse silo, three orifice sizes; a 1:20 mixture has no Beverloo reference)."""
import harness

TIER = "long"
TITLE = "bidisperse hopper: polydisperse neighbour search"


def particle_steps(series):
    steps, counts = series["step"], series["particles"]
    return sum(counts[k] * (steps[k + 1] - steps[k]) for k in range(len(steps) - 1))


def run(ctx):
    import shutil
    base = harness.load_case("bidisperse_hopper.yaml")
    shutil.copy(harness.HERE / "cases" / "hopper.stl", ctx.workdir / "hopper.stl")
    base["simulation"]["end_time"] = 0.15  # the first particles leave the outlet at about 0.13 s
    variants = {
        "bidisperse, hierarchical grid": base,
        "monodisperse (small only)": harness.variant(base, particles=[base["particles"][0]]),
        "bidisperse, linked cells": harness.variant(base, **{"simulation.neighbour_search": "linked_cells"}),
    }
    costs, visits, rows = {}, {}, []
    for label, case in variants.items():
        before = ctx.wall_seconds
        out = ctx.case(case, label.split(",")[0].replace(" ", "_") + ("_cells" if "linked" in label else ""))
        seconds = ctx.wall_seconds - before
        series = harness.read_csv(out / "energy.csv")
        state = harness.read_csv_json(out / "final_state.json")
        costs[label] = seconds / particle_steps(series)
        visits[label] = series["candidate_pairs"][-1] / particle_steps(series)
        rows.append(f"| {label} | {state['inserted_during_run']} | {state['removed_during_run']} | "
                    f"{visits[label]:.2f} | {1e9 * costs[label]:.0f} |")
        ctx.expect(f"{label}: particles conserved (inserted - removed - present)",
                   state["inserted_during_run"] - state["removed_during_run"] - state["particles"], 0, abs_tol=0,
                   source="bookkeeping")
        ctx.expect(f"{label}: the hopper discharges (removed > 0)", min(state["removed_during_run"], 1), 1, abs_tol=0,
                   source="flow")
        if label.startswith("bidisperse, hier"):
            axes = ctx.new_figure()
            axes[0][0].plot(series["time"], series["particles"], label="particles in the scene")
            axes[0][0].set_xlabel("t [s]")
            axes[0][0].set_ylabel("particles")
            axes[0][0].legend()
    ratio = costs["bidisperse, hierarchical grid"] / costs["monodisperse (small only)"]
    speedup = costs["bidisperse, linked cells"] / costs["bidisperse, hierarchical grid"]
    ctx.markdown = "\n".join(["| run | inserted | removed | candidate pairs per particle-step | ns per particle-step |",
                              "|---|---|---|---|---|"] + rows +
                             ["", f"Wall time per particle-step, bidisperse (1:20) / monodisperse: {ratio:.2f}; "
                                  f"linked cells / hierarchical grid at 1:20: {speedup:.2f} (one run each, shared machine)."])
    print(ctx.markdown)
    # The work of the search, counted (not timed): the hierarchical grid must propose fewer candidate pairs
    # than linked cells sized by the largest particle.
    ctx.expect("candidate pairs: hierarchical grid < linked cells at 1:20",
               1.0 if visits["bidisperse, hierarchical grid"] < visits["bidisperse, linked cells"] else 0.0, 1.0,
               abs_tol=0, source="hierarchical grid")
