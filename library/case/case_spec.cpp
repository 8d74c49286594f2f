#include "case/case_spec.hpp"

#include "protocol/build_protocol.hpp"

#include "params/common_specs.hpp"

namespace dpm {
namespace {

Spec simulationSpec() {
  Spec s("simulation", "time, domain and global settings of the run");
  s.string("name", "name of the run (default: the case file's name without extension)").optional();
  s.real("end_time", Dimension::Time(), "simulated time at which the run ends").in(Range::positive());
  s.real("time_step", Dimension::Time(),
         "integration time step (default: 1/50 of the shortest contact duration in the case, finer where a "
         "strongly damped linear contact needs it)")
      .optional()
      .in(Range::positive());
  s.boolean("allow_unsafe_time_step",
            "run even if 'time_step' exceeds 1/10 of the shortest contact duration (results may be wrong)")
      .byDefault("false");
  s.section("domain", boxSpec(), "the simulation domain; periodic boundaries act on its faces");
  s.vector("gravity", Dimension::Acceleration(), "gravitational acceleration").byDefault("0 0 0");
  s.real("max_overlap", Dimension::none(),
         "an overlap above this fraction of the smaller radius stops the run (the contact is too soft)")
      .byDefault("0.5")
      .in(Range{0.0, 1.0, true, false});
  {
    Spec overlap("initial_overlap",
                 "accept particles that overlap at the start: a packing made by another code or with another contact "
                 "law (force_at_start: zero), or one settled by dpmapp under this case's law (force_at_start: full)");
    overlap.real("allow", Dimension::none(),
                 "the largest initial overlap accepted, as a fraction of the smaller radius (of the particle for a "
                 "wall); a larger one is refused; below 'max_overlap'")
        .in(Range{0.0, 1.0, true, false});
    overlap.choice("force_at_start", {"zero", "full"},
                   "zero: each contact's overlap at t = 0 is an offset its normal force does not count, so the scene "
                   "starts without a force jump; the offset is kept until the contact opens and follows it down as it "
                   "opens (it never pushes). full: the overlaps act with the force of the contact law at once (they "
                   "are the forces that held the packing up in the run that made it)")
        .byDefault("zero");
    s.section("initial_overlap", std::move(overlap),
              "initial overlaps accepted (default: refused, beyond 0.1% of the radius)")
        .optional();
  }
  s.choice("neighbour_search", {"auto", "linked_cells", "hierarchical_grid"},
           "how contacts are found; auto takes the hierarchical grid when the largest radius is at least 3 times the "
           "smallest (including particles inserted during the run)")
      .byDefault("auto");
  s.choice("contact_kernel", {"auto", "general"},
           "auto: particle pairs use a force kernel compiled for the scene's contact law when one exists (linear "
           "spring-dashpot with Coulomb friction or without friction, or with Coulomb friction and spring-dashpot-slider "
           "rolling resistance; Hertz with Mindlin; not with initial_overlap's offsets); general: the kernel that "
           "reads every slot for each contact. The results are the same bit for bit; 'general' is there to "
           "measure the cost of generality")
      .byDefault("auto");
  s.real("neighbour_skin", Dimension::Length(),
         "the Verlet skin: pairs closer than contact + skin are listed, and the list is rebuilt once a particle has "
         "moved half the skin. Larger: fewer rebuilds, more listed pairs to test each step; a fast dense flow (an "
         "avalanche, a dam break) gains from a skin of the order of its speed times a few hundred steps. Default: "
         "a tenth of the smallest diameter (right for the benchmarks' gases and for slow packings). summary.json "
         "reports the rebuilds (neighbour_list) to judge it by")
      .optional()
      .in(Range::positive());
  s.integer("sort_every_rebuilds",
            "sort the particles by cell every this many neighbour-list rebuilds, so that neighbours stay near in "
            "memory as the scene mixes; 0 keeps the order of insertion")
      .byDefault("10")
      .in(Range::atLeast(0));
  s.choice("outside_domain", {"delete", "warn", "stop"},
           "what happens to a particle whose centre leaves the domain across a face that is not periodic: stop (the "
           "run fails, naming the particle: an escape is usually a leak in the walls or an unstable step, which must "
           "not pass unseen), delete (removed, counted in summary.json as left_domain, the energy it carries booked "
           "as removed: for open scenes), warn (kept and simulated; the count outside at the end is reported). "
           "Checked when the neighbour list is rebuilt, so a particle is at most half the skin beyond the face by then")
      .byDefault("stop");
  s.integer("seed", "seed of the random number generator (same seed, same run)").byDefault("1").in(Range::atLeast(0));
  return s;
}

Spec speciesSpec() {
  Spec s("species", "a material, named so that particles, walls and contact laws can refer to it");
  s.defines("name", "species", "unique name of the species");
  s.real("density", Dimension::Density(), "particle density").in(Range::positive());
  s.real("youngs_modulus", Dimension::Pressure(), "Young's modulus E (needed by elastic laws such as hertz, mindlin)")
      .optional()
      .in(Range::positive());
  s.real("poisson_ratio", Dimension::none(), "Poisson's ratio").byDefault("0.3").in({-1.0, 0.5, true, true});
  s.boolean("rigid", "infinitely stiff (for wall materials): drops out of the effective moduli").byDefault("false");
  return s;
}

Spec contactLawSpec() {
  Spec s("contact_law", "the contact law between two species, composed of slots");
  s.references("species", "species",
               "the two species this law acts between; leave out to make it the default for every pair not listed")
      .optional()
      .count(2);
  s.component("normal", "normal_force", "normal force slot");
  s.component("tangential", "tangential_force", "tangential force slot (leave out for frictionless contacts)")
      .optional();
  s.component("rolling", "rolling_resistance", "rolling resistance slot (leave out for none)").optional();
  s.component("torsion", "torsion_resistance", "torsion resistance slot (leave out for none)").optional();
  s.component("adhesion", "adhesion", "adhesion slot (leave out for none)").optional();
  return s;
}

Spec checkpointSpec() {
  Spec s("checkpoint", "when the run saves its whole state, to continue after a stop (dpmapp resume <folder>)");
  s.boolean("enabled", "write checkpoints at all (also on SIGINT/SIGTERM and at the end)").byDefault("true");
  s.real("interval", Dimension::Time(), "simulated time between checkpoints").optional().in(Range::positive());
  s.integer("every_steps", "steps between checkpoints, instead of 'interval'").optional().in(Range::atLeast(1));
  s.real("every_wall_seconds", Dimension::Time(),
         "wall-clock time between checkpoints, whatever the simulated time (bounds what a crash can cost)")
      .byDefault("1800 s")
      .in(Range::positive());
  s.integer("keep", "how many of the newest checkpoints to keep in <run folder>/checkpoints").byDefault("2").in(
      Range::atLeast(1));
  s.boolean("at_end", "write one at the end of the run, so that it can be continued with a later end_time")
      .byDefault("true");
  return s;
}

Spec buildCaseSpec() {
  Spec s("case", "a dpmapp case: what to simulate and what to write");
  s.section("simulation", simulationSpec(), "time, domain and global settings");
  s.sectionList("parameters", parameterSpec(),
                "named numbers every expression of the case may use, which events may change (set_parameter)");
  s.sectionList("species", speciesSpec(), "the materials");
  s.sectionList("contact_laws", contactLawSpec(),
                "contact laws per species pair; unlisted pairs use the law without 'species', or else the "
                "harmonic mean of the two species' own laws");
  s.componentList("particles", "insertion", "how particles are created before the first step");
  s.componentList("motions", "motion",
                  "held particles: the species whose particles are fixed or moved by a prescribed motion instead of "
                  "being integrated (rough bases, belts, rough rotating walls)");
  s.componentList("walls", "wall", "walls");
  s.componentList("measurements", "measurement",
                  "named quantities of the run, for event conditions and the measurement_series output");
  s.sectionList("events", eventSpec(), "what happens to the run at a time or when a condition becomes true");
  s.sectionList("controllers", controllerSpec(), "PID laws that drive an actuator (a wall's velocity) so that a "
                                                 "measurement follows a target (a servo lid at a pressure)");
  s.componentList("boundaries", "boundary", "boundary conditions");
  s.componentList("outputs", "output", "results written during the run");
  s.componentList("stages", "stage", "analysis stages run after the simulation, in order");
  s.section("checkpoint", checkpointSpec(), "checkpoints for restarts (all defaults if left out)").optional();
  return s;
}

}  // namespace

const Spec& caseSpec() {
  static const Spec spec = buildCaseSpec();
  return spec;
}

}  // namespace dpm
