// Simulation::saveState / restoreState: the evolving state of a run for checkpoints. The case rebuilds
// everything else (species, laws, wall shapes and motions, settings), so a checkpoint stays small and a
// restart reads the physics from the same case the run started with.
#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>

#include "engine/simulation.hpp"
#include "io/binary_stream.hpp"

namespace dpm {
namespace {

template <class Part>
void saveParts(BinaryWriter& out, const char* name, const std::vector<std::unique_ptr<Part>>& parts) {
  BinaryWriter all;
  all.put<std::uint64_t>(parts.size());
  for (const auto& part : parts) {
    BinaryWriter one;
    part->saveState(one);
    all.putString(one.bytes());
  }
  out.putSection(name, all);
}

template <class Part>
void restoreParts(BinaryReader& in, const char* name, std::vector<std::unique_ptr<Part>>& parts) {
  BinaryReader all = in.section(name);
  const auto n = all.get<std::uint64_t>();
  if (n != parts.size())
    all.fail("the checkpoint has " + std::to_string(n) + " " + name + ", the case " + std::to_string(parts.size()));
  for (auto& part : parts) {
    BinaryReader one(all.getBytes(), "one of the " + std::string(name));
    part->restoreState(one);
    one.expectEnd();
  }
  all.expectEnd();
}

// The energy audit's totals, in checkpoint order (pointers to const for a const ledger).
template <class Ledger>
auto auditedEnergies(Ledger& l) {
  return std::array{&l.normal, &l.adhesion, &l.tangential, &l.rolling, &l.torsion, &l.storedAtStart,
                    &l.dissipatedNormal, &l.dissipatedTangential, &l.dissipatedRolling, &l.dissipatedTorsion};
}

}  // namespace

void Simulation::saveState(BinaryWriter& out) const {
  BinaryWriter clock;
  clock.put(time_);
  clock.put(step_);
  clock.put(settings_.timeStep);
  clock.put(range_);
  clock.put(reach_);
  clock.put<std::uint64_t>(inserted_);
  clock.put<std::uint64_t>(removed_);
  clock.put(candidatePairs_);
  for (double e : {energy_.start, energy_.wallWork, energy_.inserted, energy_.removed, energy_.wrapped}) clock.put(e);
  std::ostringstream random;
  random << rng_;
  clock.putString(random.str());
  out.putSection("clock", clock);

  BinaryWriter particles;
  particles_.saveState(particles);
  out.putSection("particles", particles);
  // Pair histories live in the Verlet list; saved together with the wall contacts' under their keys.
  ContactHistory all = history_;
  for (const auto& [key, state] : touchingPairs(particles_.id)) all.state(key, step_) = state;
  BinaryWriter history;
  all.saveState(history, settings_.offsetInitialOverlaps);
  out.putSection("contact_history", history);
  // The list itself is rebuilt on restart from the positions it was built from, so that it is the same
  // list (same pairs, same order, same ghosts) as the run that was saved, and the run goes on bit for bit.
  BinaryWriter list;
  list.putArray(referencePosition_);
  list.put<std::uint64_t>(rebuilds_);
  out.putSection("neighbour_list", list);
  saveParts(out, "walls", walls_);
  saveParts(out, "inserters", runInserters_);
  saveParts(out, "boundaries", runBoundaries_);
  if (!motions_.empty()) {  // a case with held particles writes and reads it
    BinaryWriter held;
    held.put(energy_.heldWork);
    saveParts(held, "motions", motions_);
    out.putSection("held_motions", held);
  }
  if (protocol_) {  // a case with measurements or events writes and reads it
    BinaryWriter protocol;
    protocol_->saveState(protocol);
    protocol.put(settings_.gravity);
    protocol.put(energy_.gravitySwitch);
    protocol.put<std::uint64_t>(wallOn_.size());
    for (char on : wallOn_) protocol.put<std::uint8_t>(on);
    // Appended later: the switches of boundaries, inserters and outputs, the parameters' values and the walls'
    // motion starts (older checkpoints end above and are read without them: everything on, as declared).
    for (const auto* on : {&boundaryOn_, &inserterOn_, &outputOn_}) {
      protocol.put<std::uint64_t>(on->size());
      for (char c : *on) protocol.put<std::uint8_t>(c);
    }
    protocol.put<std::uint64_t>(parameters_ ? parameters_->size() : 0);
    for (std::size_t k = 0; parameters_ && k < parameters_->size(); ++k) protocol.put(parameters_->value(k));
    for (const auto& w : walls_) protocol.put(w->motionStart());
    out.putSection("protocol", protocol);
  }
  if (settings_.energyAudit) {  // the same case writes and reads it
    BinaryWriter audit;
    for (const double* e : auditedEnergies(ledger_)) audit.put(*e);
    audit.put<std::uint8_t>(ledger_.started);
    out.putSection("energy_audit", audit);
  }
  if (leftDomain_ > 0) {  // optional, last: checkpoints of runs where none left (and older ones) lack it
    BinaryWriter exits;
    exits.put<std::uint64_t>(leftDomain_);
    out.putSection("domain_exits", exits);
  }
}

void Simulation::restoreState(BinaryReader& in) {
  BinaryReader clock = in.section("clock");
  const double time = clock.get<double>();
  const long step = clock.get<long>();
  const double timeStep = clock.get<double>();
  if (!std::isfinite(time) || step < 0) clock.fail("the time or step is not valid");
  if (timeStep != settings_.timeStep) {
    std::ostringstream m;
    m.precision(17);
    m << "the checkpoint's time step " << timeStep << " s differs from the case's " << settings_.timeStep
      << " s: the case changed something that sets the time step";
    clock.fail(m.str());
  }
  const double range = clock.get<double>(), reach = clock.get<double>();
  if (!(range >= 0) || !std::isfinite(range) || !std::isfinite(reach)) clock.fail("the interaction range is not valid");
  const auto inserted = clock.get<std::uint64_t>(), removed = clock.get<std::uint64_t>();
  const auto candidates = clock.get<std::uint64_t>();
  EnergyBalance energy;
  for (double* e : {&energy.start, &energy.wallWork, &energy.inserted, &energy.removed, &energy.wrapped})
    *e = clock.get<double>();
  std::istringstream random(clock.getString());
  std::mt19937_64 rng;
  random >> rng;
  if (!random) clock.fail("the random-number state cannot be read");
  clock.expectEnd();

  ParticleStore particles;
  BinaryReader particleData = in.section("particles");
  particles.restoreState(particleData, laws_.speciesCount(), static_cast<int>(motions_.size()));
  particleData.expectEnd();
  // The neighbour search is sized for the largest particle the case can make; a larger one would miss contacts.
  for (std::size_t i = 0; i < particles.owned(); ++i)
    if (2 * particles.radius[i] + reach > range * (1 + 1e-12))
      particleData.fail("particle " + std::to_string(particles.id[i]) + " is larger than any the case can create");
  ContactHistory history;
  BinaryReader historyData = in.section("contact_history");
  history.restoreState(historyData, settings_.offsetInitialOverlaps);
  historyData.expectEnd();
  BinaryReader listData = in.section("neighbour_list");
  std::vector<Vec3> reference = listData.getArray<Vec3>();
  const auto rebuilds = listData.get<std::uint64_t>();
  listData.expectEnd();
  if (reference.size() != particles.owned())
    listData.fail("the neighbour list's positions are for " + std::to_string(reference.size()) + " particles, not " +
                  std::to_string(particles.owned()));
  for (const auto& x : reference)
    if (!x.allFinite()) listData.fail("a neighbour-list position is not finite");
  restoreParts(in, "walls", walls_);
  restoreParts(in, "inserters", runInserters_);
  restoreParts(in, "boundaries", runBoundaries_);
  double heldWork = 0;
  if (!motions_.empty()) {
    BinaryReader held = in.section("held_motions");
    heldWork = held.get<double>();
    if (!std::isfinite(heldWork)) held.fail("the work of the held particles is not finite");
    restoreParts(held, "motions", motions_);
    held.expectEnd();
  }
  Vec3 gravity = settings_.gravity;
  double gravitySwitch = 0;
  std::vector<char> wallOn, boundaryOn, inserterOn, outputOn;
  std::vector<double> parameterValues, motionStarts;
  if (protocol_) {
    BinaryReader protocol = in.section("protocol");
    protocol_->restoreState(protocol);
    gravity = protocol.getVec3();
    gravitySwitch = protocol.get<double>();
    if (!gravity.allFinite() || !std::isfinite(gravitySwitch)) protocol.fail("the gravity is not finite");
    const auto walls = protocol.get<std::uint64_t>();
    if (walls != 0 && walls != walls_.size()) protocol.fail("the wall switches are for another number of walls");
    for (std::uint64_t k = 0; k < walls; ++k) wallOn.push_back(static_cast<char>(protocol.get<std::uint8_t>() != 0));
    if (protocol.remaining() > 0) {
      const std::size_t counts[] = {runBoundaries_.size(), runInserters_.size(), outputCount_};
      const char* what[] = {"run-time boundaries", "run-time inserters", "outputs"};
      std::vector<char>* into[] = {&boundaryOn, &inserterOn, &outputOn};
      for (int s = 0; s < 3; ++s) {
        const auto n = protocol.get<std::uint64_t>();
        if (n != 0 && n != counts[s])
          protocol.fail(std::string("the checkpoint's event switches are for another number of ") + what[s] +
                        (s == 2 ? " (an event had switched an output off or on: a restart of such a run keeps the case's "
                                  "'outputs' list; restart from a checkpoint before the switch to change it)"
                                : ""));
        for (std::uint64_t k = 0; k < n; ++k) into[s]->push_back(static_cast<char>(protocol.get<std::uint8_t>() != 0));
      }
      const auto n = protocol.get<std::uint64_t>();
      if (n != (parameters_ ? parameters_->size() : 0)) protocol.fail("the checkpoint has another number of parameters");
      for (std::uint64_t k = 0; k < n; ++k) {
        parameterValues.push_back(protocol.get<double>());
        if (!std::isfinite(parameterValues.back())) protocol.fail("a parameter's value is not finite");
      }
      for (std::size_t k = 0; k < walls_.size(); ++k) {
        motionStarts.push_back(protocol.get<double>());
        if (!(motionStarts.back() == -1 || (motionStarts.back() >= 0 && motionStarts.back() <= time)) ||
            (motionStarts.back() >= 0 && !walls_[k]->startsByEvent()))
          protocol.fail("a wall's motion start is not valid");
      }
    }
    protocol.expectEnd();
  }
  ContactEnergyLedger ledger;
  if (settings_.energyAudit) {
    BinaryReader audit = in.section("energy_audit");
    for (double* e : auditedEnergies(ledger)) {
      *e = audit.get<double>();
      if (!std::isfinite(*e)) audit.fail("an audited energy is not finite");
    }
    ledger.started = audit.get<std::uint8_t>() != 0;
    audit.expectEnd();
  }
  std::uint64_t leftDomain = 0;
  if (in.remaining() > 0) {
    BinaryReader exits = in.section("domain_exits");
    leftDomain = exits.get<std::uint64_t>();
    exits.expectEnd();
    if (leftDomain > removed) exits.fail("more particles left the domain than were removed");
  }

  // All read and checked: take it over.
  time_ = time;
  step_ = step;
  range_ = range;
  reach_ = reach;
  inserted_ = inserted;
  removed_ = removed;
  leftDomain_ = leftDomain;
  candidatePairs_ = candidates;
  energy_ = energy;
  energy_.heldWork = heldWork;
  energy_.gravitySwitch = gravitySwitch;
  settings_.gravity = gravity;
  wallOn_ = std::move(wallOn);
  boundaryOn_ = std::move(boundaryOn);
  inserterOn_ = std::move(inserterOn);
  outputOn_ = std::move(outputOn);
  for (std::size_t k = 0; k < parameterValues.size(); ++k) parameters_->set(k, parameterValues[k]);
  for (std::size_t k = 0; k < motionStarts.size(); ++k) walls_[k]->restoreMotionStart(motionStarts[k]);
  if (protocol_) protocol_->reapplyControllers(*this);
  ledger_ = ledger;
  rng_ = rng;
  particles_ = std::move(particles);
  std::unordered_map<std::uint64_t, ContactState> pairStates;
  history_ = ContactHistory{};
  history.forEach([&](std::uint64_t key, const ContactState& state, long lastStep) {
    if (ContactHistory::isWallKey(key))
      history_.state(key, lastStep) = state;
    else
      pairStates.emplace(key, state);
  });
  // The list as it was built: from the reference positions, then the particles where they are now.
  std::vector<Vec3> now = particles_.position;
  std::copy(reference.begin(), reference.end(), particles_.position.begin());
  makeGhosts();
  listPairs(pairStates);
  seedingOffsets_ = false;  // recorded at the start of the run that was saved
  std::copy(now.begin(), now.end(), particles_.position.begin());
  updateGhosts();
  rebuilds_ = rebuilds;
  candidatePairs_ = candidates;  // listPairs counted its own candidates
  forcesReady_ = true;  // the forces of this state were saved with the particles
}

}  // namespace dpm
