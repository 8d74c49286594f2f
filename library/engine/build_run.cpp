#include "engine/build_run.hpp"

#include <algorithm>
#include <filesystem>
#include <functional>
#include <limits>
#include <map>
#include <random>
#include <set>
#include <sstream>

#include "contact/contact_table.hpp"
#include "core/diagnostics.hpp"
#include "core/text.hpp"
#include "engine/build_context.hpp"
#include "engine/scene_rules.hpp"
#include "engine/time_step.hpp"
#include "expr/parameters.hpp"
#include "insertion/inserter.hpp"
#include "motion/held_motion.hpp"
#include "protocol/build_protocol.hpp"
#include "io/run_paths.hpp"
#include "registry/factory.hpp"

namespace dpm {
namespace {

// Builds every component of a list, collecting the errors of all of them.
template <class Product>
std::vector<std::unique_ptr<Product>> buildAll(const ParamsList& list, BuildContext& context, Diagnostics& errors) {
  std::vector<std::unique_ptr<Product>> built;
  for (const auto& item : list) {
    try {
      built.push_back(Factory<Product>::make(item, context));
    } catch (const CaseError& e) {
      for (const auto& d : e.diagnostics().items()) errors.error(d.where, d.message);
    }
  }
  return built;
}

// Steps of a run in which nothing can touch (a lone particle): any step is exact there.
constexpr double kFreeFlightSteps = 1000;

void throwIfAny(const Diagnostics& errors) {
  if (!errors.empty()) throw CaseError(errors);
}

std::string joinNames(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

// The motion that holds each species (its index in `motions`), or ParticleStore::kFree.
std::vector<std::int16_t> heldSpecies(const ParamsList& motions, const SpeciesTable& species, Diagnostics& errors) {
  std::vector<std::int16_t> of(static_cast<std::size_t>(species.size()), ParticleStore::kFree);
  if (motions.size() > 32767) errors.error(motions.front().where, "more than 32767 motions");
  for (std::size_t k = 0; k < motions.size() && k < 32767; ++k)
    for (const auto& name : motions[k].strings("species")) {
      auto& m = of.at(static_cast<std::size_t>(species.index(name)));
      if (m != ParticleStore::kFree)
        errors.error(motions[k].whereOf("species"), "species '" + name + "' is already held by motions[" +
                                                        std::to_string(m) + "]: a species has one motion");
      else
        m = static_cast<std::int16_t>(k);
    }
  return of;
}

// A wall that waits for an event ('motion_starts: by_event') must have one: else it never moves, which is
// surely not what the case means.
void checkWallsStartedByEvents(const Params& root, Diagnostics& errors) {
  std::set<long> started;
  for (const auto& event : root.list("events"))
    for (const auto& action : event.list("actions"))
      if (action.type == "start_wall_motion") started.insert(action.integer("wall"));
  const ParamsList& walls = root.list("walls");
  for (std::size_t k = 0; k < walls.size(); ++k)
    if (walls[k].has("motion_starts") && walls[k].string("motion_starts") == "by_event" &&
        started.count(static_cast<long>(k)) == 0)
      errors.error(walls[k].whereOf("motion_starts"),
                   "walls[" + std::to_string(k) + "] waits for an event to start its motion, but no event has a "
                   "start_wall_motion action for it: add one, or leave 'motion_starts' out (at_start)");
}

}  // namespace

RunPlan buildRun(const LoadedCase& loaded, const BuildLimits& limits) {
  const Params& root = loaded.params;
  const Params& sim = root.section("simulation");
  Diagnostics errors;
  RunPlan plan;
  plan.name = sim.has("name") ? sim.string("name") : std::filesystem::path(loaded.path).stem().string();
  // The run folder is <name>_output in the working folder: the name must not lead out of it.
  if (sim.has("name") && !isPlainFileName(plan.name))
    errors.error(sim.whereOf("name"), "'name' must be a plain name (no '/', no '..', not starting with '.'), "
                                      "got '" + plan.name + "': the run folder '<name>_output' is made in the "
                                      "working folder (choose another place with -o)");

  SimulationSettings settings;
  settings.endTime = sim.real("end_time");
  settings.gravity = sim.vector("gravity");
  settings.maxOverlapFraction = sim.real("max_overlap");
  if (sim.has("initial_overlap")) {
    const Params& overlap = sim.section("initial_overlap");
    settings.initialOverlap = overlap.real("allow");
    settings.offsetInitialOverlaps = overlap.string("force_at_start") == "zero";
    if (settings.initialOverlap >= settings.maxOverlapFraction)
      errors.error(overlap.whereOf("allow"), "'allow' (" + formatNumber(settings.initialOverlap) +
                                                 ") must be below simulation.max_overlap (" +
                                                 formatNumber(settings.maxOverlapFraction) +
                                                 "), the overlap that stops the run");
  }
  const Params& domain = sim.section("domain");
  settings.domain = {domain.vector("min"), domain.vector("max")};
  if ((settings.domain.max.array() <= settings.domain.min.array()).any())
    errors.error(domain.whereOf("max"), "'max' of the domain must be above 'min' in every axis");
  throwIfAny(errors);

  SpeciesTable species;
  for (const auto& s : root.list("species"))
    species.add({s.string("name"), s.real("density"), s.has("youngs_modulus") ? s.real("youngs_modulus") : 0,
                 s.real("poisson_ratio"), s.boolean("rigid"), s.where});

  std::mt19937_64 rng(static_cast<std::uint64_t>(sim.integer("seed")));
  BuildContext context(species, settings.domain, settings.endTime, rng,
                       std::filesystem::path(loaded.path).parent_path());
  // What a component may allocate for itself (a coarse-graining grid), as the resource guard budgets particles.
  context.memoryBudgetBytes = limits.maxMemoryBytes > 0 ? limits.maxMemoryBytes : machineMemoryBytes();

  context.parameters = loaded.parameters ? loaded.parameters : std::make_shared<Parameters>();
  // Walls first (they need nothing else): regions may be the inside of a wall (inside_wall).
  auto walls = buildAll<Wall>(root.list("walls"), context, errors);
  context.wallCount = walls.size();
  if (walls.size() == root.list("walls").size()) {
    context.walls = &walls;
    for (const auto& w : root.list("walls")) context.wallTypes.push_back(w.type);
  }
  // What events may switch: the boundaries and insertions that act during the run, by their place in the case.
  std::vector<std::unique_ptr<Boundary>> runBoundaries;
  for (const auto& item : root.list("boundaries")) {
    context.boundaryTypes.push_back(item.type);
    context.runBoundaryOf.push_back(-1);
    try {
      auto b = Factory<Boundary>::make(item, context);
      b->configure(context.topology);
      if (b->actsDuringRun()) {
        context.runBoundaryOf.back() = static_cast<long>(runBoundaries.size());
        runBoundaries.push_back(std::move(b));
      }
    } catch (const CaseError& e) {
      for (const auto& d : e.diagnostics().items()) errors.error(d.where, d.message);
      context.runBoundaryOf.back() = 0;  // the run stops at this error: no second message about switching it
    }
  }
  settings.topology = context.topology;
  auto inserters = buildAll<Inserter>(root.list("particles"), context, errors);
  long runInserters = 0;
  for (std::size_t k = 0; k < root.list("particles").size(); ++k) {
    context.insertionTypes.push_back(root.list("particles")[k].type);
    // (When some failed to build, the run stops at their errors: no second message about switching them.)
    const bool built = inserters.size() == root.list("particles").size();
    context.runInserterOf.push_back(!built ? 0 : inserters[k]->actsDuringRun() ? runInserters++ : -1);
  }
  auto motions = buildAll<HeldMotion>(root.list("motions"), context, errors);
  context.outputCount = root.list("outputs").size();
  checkParameters(root, errors);
  for (const auto& m : root.list("motions")) context.motionTypes.push_back(m.type);
  auto protocol = buildProtocol(root, context, errors);
  checkWallsStartedByEvents(root, errors);
  const std::vector<std::int16_t> motionOfSpecies = heldSpecies(root.list("motions"), species, errors);
  for (const auto& item : root.list("particles"))  // a bed is generated, not settled: it must not move under a flow
    if (item.type == "rough_base" &&
        motionOfSpecies[static_cast<std::size_t>(species.index(item.string("species")))] == ParticleStore::kFree)
      errors.error(item.whereOf("species"), "the rough_base's species '" + item.string("species") +
                                                "' is not held: add it to 'motions', e.g. motions: [{type: fixed, "
                                                "species: " + item.string("species") + "}]");
  plan.outputs = buildAll<Output>(root.list("outputs"), context, errors);
  for (const auto& o : root.list("outputs")) plan.outputTypes.push_back(o.type);
  // The energy balance needs the contacts' own account of what they store and dissipate, and so does the
  // elastic_energy measurement; a stress measurement needs the contacts of every force computation.
  settings.energyAudit =
      std::count(plan.outputTypes.begin(), plan.outputTypes.end(), "energy_balance") > 0 || context.energyAudit;
  settings.recordContactsAlways = context.recordContacts;
  {
    const Params& c = root.section("checkpoint");
    plan.checkpoints.enabled = c.boolean("enabled");
    if (c.has("interval") && c.has("every_steps"))
      errors.error(c.whereOf("every_steps"), "give either 'interval' or 'every_steps', not both");
    if (c.has("interval")) plan.checkpoints.trigger = Trigger::everyTime(c.real("interval"));
    if (c.has("every_steps")) plan.checkpoints.trigger = Trigger::everySteps(c.integer("every_steps"));
    plan.checkpoints.wallSeconds = c.real("every_wall_seconds");
    plan.checkpoints.keep = static_cast<int>(c.integer("keep"));
    plan.checkpoints.atEnd = c.boolean("at_end");
  }
  plan.stages = buildAll<Stage>(root.list("stages"), context, errors);
  for (std::size_t k = 0; k < plan.stages.size(); ++k)
    if (Output* sampler = plan.stages[k]->duringRun()) plan.samplingStages.emplace_back(k, sampler);
  if (plan.outputs.size() == root.list("outputs").size() && plan.stages.size() == root.list("stages").size()) {
    std::vector<FilesOfComponent> files;
    for (std::size_t k = 0; k < plan.outputs.size(); ++k)
      files.push_back({root.list("outputs")[k].where,
                       "outputs[" + std::to_string(k) + "] ('" + root.list("outputs")[k].type + "')",
                       plan.outputs[k]->fileNames(), root.list("outputs")[k].has("file")});
    for (std::size_t k = 0; k < plan.stages.size(); ++k)
      files.push_back({root.list("stages")[k].where,
                       "stages[" + std::to_string(k) + "] ('" + root.list("stages")[k].type + "')",
                       plan.stages[k]->fileNames(), root.list("stages")[k].has("file")});
    checkDistinctFiles(files, errors);
  }
  checkWallsAgainstPeriodicAxes(walls, root.list("walls"), settings.domain, settings.topology, errors);
  throwIfAny(errors);
  // Before anything is allocated: does what the insertions ask for fit in memory?
  checkResources(inserters, !runBoundaries.empty(), limits, errors);
  throwIfAny(errors);

  ParticleStore particles;
  const ParamsList& insertions = root.list("particles");
  std::vector<std::uint64_t> firstIdOf;  // the first particle id each insertion made
  for (auto& inserter : inserters) {
    firstIdOf.push_back(particles.nextId());
    try {
      inserter->insert(particles, context);
    } catch (const CaseError& e) {
      for (const auto& d : e.diagnostics().items()) errors.error(d.where, d.message);
    }
  }
  throwIfAny(errors);
  plan.startedFrom = context.sources;
  for (const auto& source : plan.startedFrom)
    plan.notes.push_back("started from " + source.file.string() + ", snapshot " + std::to_string(source.snapshot) +
                         " at t = " + formatNumber(source.snapshotTime) + " s (" + std::to_string(source.particles) +
                         " particles, " + source.checksum + ")");

  // What run-time inserters will add: its species and smallest sizes.
  std::vector<std::pair<int, double>> future;
  double futureLargest = 0;
  for (const auto& inserter : inserters)
    if (inserter->actsDuringRun()) {
      for (int sp : inserter->runTimeSpecies()) future.emplace_back(sp, inserter->smallestRadius());
      futureLargest = std::max(futureLargest, inserter->largestRadius());
    }
  if (particles.owned() == 0 && future.empty())
    errors.error(root.whereOf("particles"), "the case creates no particles; add an insertion under 'particles'");
  throwIfAny(errors);

  // Which species pairs can touch: particle-particle and particle-wall. A like pair needs two particles of
  // the species (a lone particle touches only walls and others), or one inserted during the run. Held
  // particles feel neither each other nor walls (they are not pushed): those pairs need no law.
  std::map<int, std::size_t> particlesOf;  // species -> how many particles it has or may get (2 = "several")
  for (std::size_t i = 0; i < particles.owned(); ++i) ++particlesOf[particles.species[i]];
  for (const auto& [sp, r] : future) particlesOf[sp] += 2;
  std::set<std::pair<int, int>> touching;
  auto held = [&](int sp) { return motionOfSpecies[static_cast<std::size_t>(sp)] != ParticleStore::kFree; };
  for (const auto& [a, countA] : particlesOf) {
    for (const auto& [b, countB] : particlesOf)
      if ((a < b || (a == b && countA >= 2)) && !(held(a) && held(b))) touching.emplace(a, b);
    if (held(a)) continue;
    for (const auto& w : walls) touching.emplace(std::min(a, w->species()), std::max(a, w->species()));
  }
  const std::vector<std::pair<int, int>> needed(touching.begin(), touching.end());
  ContactTable laws;
  try {
    laws = ContactTable::build(root.list("contact_laws"), species, needed, context, plan.notes);
  } catch (const CaseError& e) {
    for (const auto& d : e.diagnostics().items()) errors.error(d.where, d.message);
    throw CaseError(errors);  // without laws there is no time step and no scene to check further
  }

  // From here on, problems are collected and reported together after the scene is built.
  // The time step: derived from the fastest contact, or the user's, checked against it.
  const SafeStep safe = safeTimeStep(particles, laws, walls, species, future);
  if (sim.has("time_step")) {
    settings.timeStep = sim.real("time_step");
    if (safe.contactDuration > 0 && settings.timeStep > safe.contactDuration / kLargestStepFraction &&
        !sim.boolean("allow_unsafe_time_step")) {
      errors.error(sim.whereOf("time_step"),
                   "time step " + formatNumber(settings.timeStep) + " s is too large for the stiffest contact (" +
                       safe.pair + ", contact duration t_c = " + formatNumber(safe.contactDuration) +
                       " s); use at most t_c/" + formatNumber(kLargestStepFraction) + " = " +
                       formatNumber(safe.contactDuration / kLargestStepFraction) + " s, leave 'time_step' out for t_c/" +
                       formatNumber(kDefaultStepFraction) + ", or set 'allow_unsafe_time_step: true'");
    }
    plan.notes.push_back("time step " + formatNumber(settings.timeStep) + " s (given)" +
                         (safe.contactDuration > 0 ? ", t_c/" + formatNumber(safe.contactDuration / settings.timeStep) : ""));
  } else if (safe.contactDuration > 0) {
    settings.timeStep = safe.defaultStep();
    plan.notes.push_back("time step " + formatNumber(settings.timeStep) + " s = t_c/" +
                         formatNumber(safe.contactDuration / settings.timeStep) + " (t_c = " +
                         formatNumber(safe.contactDuration) + " s, " + safe.pair +
                         (settings.timeStep < safe.contactDuration / kDefaultStepFraction ? "; finer to resolve the damping"
                                                                                          : "") + ")");
  } else {
    // Nothing can touch: free flight under gravity is integrated exactly by velocity Verlet at any step, so
    // the step only sets how often outputs and boundaries can act.
    settings.timeStep = settings.endTime / kFreeFlightSteps;
    plan.notes.push_back("time step " + formatNumber(settings.timeStep) + " s = end_time/" +
                         formatNumber(kFreeFlightSteps) + " (no particle can touch another or a wall)");
  }

  // A periodic axis must be long enough that a particle never meets two images of the same neighbour:
  // longer than twice the largest centre distance of two touching particles, R1 + R2 for the two largest
  // particles there can be (one large sphere among small ones may fill much of the period).
  double largest = 0, second = 0;
  auto consider = [&](double r) {
    if (r > largest) std::swap(r, largest);
    second = std::max(second, r);
  };
  for (std::size_t i = 0; i < particles.owned(); ++i) consider(particles.radius[i]);
  if (futureLargest > 0) consider(futureLargest), consider(futureLargest);  // insertion may add many of these
  for (int a = 0; a < 3; ++a)
    if (settings.topology.periodic[static_cast<std::size_t>(a)] && settings.domain.size()[a] <= 2 * (largest + second))
      errors.error(domain.where, std::string("the domain is too short in the periodic axis ") + char('x' + a) +
                                     ": " + formatNumber(settings.domain.size()[a]) +
                                     " m is not more than twice the contact distance of the two largest particles (" +
                                     formatNumber(largest + second) + " m)");

  // Neighbour search: the hierarchical grid pays off once sizes differ by a factor of about 3.
  double smallestRadius = largest;
  for (std::size_t i = 0; i < particles.owned(); ++i) smallestRadius = std::min(smallestRadius, particles.radius[i]);
  for (const auto& [sp, r] : future) smallestRadius = std::min(smallestRadius, r);
  const std::string search = sim.string("neighbour_search");
  settings.hierarchicalGrid = search == "hierarchical_grid" || (search == "auto" && largest >= 3 * smallestRadius);
  // A tenth of the smallest diameter: at the benchmarks' speeds the list then lasts hundreds of steps, while
  // it holds only about a third more pairs than touch.
  settings.skin = sim.has("neighbour_skin") ? sim.real("neighbour_skin") : 0.2 * smallestRadius;
  settings.generalContactKernel = sim.string("contact_kernel") == "general";
  const std::string outside = sim.string("outside_domain");
  settings.outsideDomain = outside == "stop"   ? OutsideDomain::Stop
                           : outside == "warn" ? OutsideDomain::Warn
                                               : OutsideDomain::Delete;
  settings.sortEveryRebuilds = static_cast<std::uint64_t>(sim.integer("sort_every_rebuilds"));
  plan.notes.push_back(std::string("neighbour search: ") + (settings.hierarchicalGrid ? "hierarchical grid" : "linked cells") +
                       (search == "auto" ? " (auto, size ratio " + formatNumber(largest / smallestRadius) + ")" : ""));

  const std::size_t count = particles.owned();
  std::vector<std::string> heldNames;
  for (std::size_t k = 0; k < motions.size(); ++k)
    heldNames.push_back(joinNames(root.list("motions")[k].strings("species")) + " " + motions[k]->describe());
  context.walls = nullptr;  // moved into the simulation
  plan.simulation = std::make_unique<Simulation>(settings, std::move(species), std::move(laws), std::move(walls),
                                                 std::move(particles));
  if (!motions.empty()) {
    plan.simulation->holdParticles(std::move(motions), motionOfSpecies);
    const auto& p = plan.simulation->particles();
    plan.notes.push_back("held particles: " + std::to_string(p.owned() - p.mobile()) + " (" + joinNames(heldNames) +
                         "), not integrated");
  }
  plan.notes.push_back("contact kernel: " + plan.simulation->contactKernelName());
  // Its own random stream, so that adding a run-time inserter does not change the initial scene.
  plan.simulation->seedRunRandom(static_cast<std::uint64_t>(sim.integer("seed")) ^ 0x9E3779B97F4A7C15ULL);
  plan.simulation->setOutputCount(plan.outputs.size());
  plan.simulation->setParameters(context.parameters);
  for (auto& b : runBoundaries) plan.simulation->addDuringRun(std::move(b));
  if (protocol) {
    plan.notes.push_back("protocol: " + std::to_string(protocol->measurements().size()) + " measurements, " +
                         std::to_string(protocol->events().size()) + " events, " +
                         std::to_string(protocol->controllers().size()) + " controllers");
    plan.simulation->setProtocol(std::move(protocol));
  }
  for (auto& inserter : inserters)
    if (inserter->actsDuringRun()) plan.simulation->addDuringRun(std::move(inserter));
  // Initial overlaps: refused beyond the start-up tolerance, or beyond what simulation.initial_overlap accepts.
  const double accepted = std::max(settings.initialOverlap, kInitialOverlapTolerance);
  if (const auto overlap = plan.simulation->largestOverlap(); overlap.relative > accepted) {
    // Name the insertions (and wall) involved, which is what the user can edit.
    auto insertionOf = [&](std::uint64_t id) {
      std::size_t k = 0;
      while (k + 1 < firstIdOf.size() && firstIdOf[k + 1] <= id) ++k;
      return k;
    };
    auto describe = [&](std::uint64_t id) {
      const std::size_t k = insertionOf(id);
      return "particle " + std::to_string(id) + " (from particles[" + std::to_string(k) + "] at line " +
             std::to_string(insertions[k].where.line) + ")";
    };
    const std::uint64_t later = overlap.wall < 0 ? overlap.second : overlap.first;
    const std::string what = overlap.wall < 0
                                 ? describe(overlap.first) + " and " + describe(overlap.second)
                                 : describe(overlap.first) + " and walls[" + std::to_string(overlap.wall) + "]" +
                                       " (line " + std::to_string(root.list("walls")[overlap.wall].where.line) + ")";
    errors.error(insertions[insertionOf(later)].where,
                 "particles overlap at the start: " + what + " overlap by " + formatNumber(overlap.depth) + " m (" +
                     formatNumber(100 * overlap.relative) + "% of the smaller radius" +
                     (settings.initialOverlap > 0
                          ? ", above simulation.initial_overlap.allow = " + formatNumber(100 * settings.initialOverlap) + "%"
                          : "") +
                     "); move them apart or make them smaller" +
                     (settings.initialOverlap > 0 ? "" : ", or accept them with simulation.initial_overlap: {allow: FRACTION}"));
  }
  throwIfAny(errors);
  plan.notes.push_back(std::to_string(count) + " particles, " + std::to_string(plan.simulation->walls().size()) +
                       " walls");
  return plan;
}

}  // namespace dpm
