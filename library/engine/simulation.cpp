#include "engine/simulation.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "contact/contact_kernel.hpp"
#include "core/diagnostics.hpp"
#include "engine/integration.hpp"
#include "neighbour/spatial_order.hpp"

namespace dpm {

Simulation::Simulation(SimulationSettings settings, SpeciesTable species, ContactTable laws,
                       std::vector<std::unique_ptr<Wall>> walls, ParticleStore particles)
    : settings_(std::move(settings)), species_(std::move(species)), laws_(std::move(laws)),
      walls_(std::move(walls)), particles_(std::move(particles)) {
  double largest = 0;
  for (std::size_t i = 0; i < particles_.owned(); ++i) largest = std::max(largest, particles_.radius[i]);
  updateRange(largest);
  bool spin = false;  // rolling or twist springs anywhere in the scene
  for (int a = 0; a < laws_.speciesCount(); ++a)
    for (int b = 0; b < laws_.speciesCount(); ++b)
      spin = spin || laws_(a, b).rolling == RollingModel::SpringDashpotSlider ||
             laws_(a, b).torsion == TorsionModel::SpringDashpotSlider;
  pairs_.keepSpinHistory(spin);
  pairs_.keepOverlapOffsets(settings_.offsetInitialOverlaps);
  seedingOffsets_ = settings_.offsetInitialOverlaps;
  wrapPeriodic();
  makeGhosts();
  buildNeighbourSearch();  // for largestOverlap() before the first forces; the pair list comes with them
  energy_.start = kineticEnergy() + potentialEnergy();
}

void Simulation::updateRange(double largestRadius) {
  // The largest centre distance at which two particles interact: two of the largest, plus adhesion reach.
  for (int a = 0; a < laws_.speciesCount(); ++a)
    for (int b = 0; b < laws_.speciesCount(); ++b) reach_ = std::max(reach_, laws_(a, b).interactionDistance());
  largestRadius_ = std::max(largestRadius_, largestRadius);
  range_ = std::max(range_, 2 * largestRadius_ + reach_);
  listValid_ = false;
}

void Simulation::buildNeighbourSearch() {
  if (settings_.hierarchicalGrid)
    hgrid_.build(particles_.position, particles_.radius, reach_ + settings_.skin);
  else
    cells_.build(particles_.position, range_ + settings_.skin);
}

void Simulation::addDuringRun(std::unique_ptr<Inserter> inserter) {
  updateRange(inserter->largestRadius());
  runInserters_.push_back(std::move(inserter));
}

void Simulation::addDuringRun(std::unique_ptr<Boundary> boundary) { runBoundaries_.push_back(std::move(boundary)); }

void Simulation::holdParticles(std::vector<std::unique_ptr<HeldMotion>> motions,
                               std::vector<std::int16_t> motionOfSpecies) {
  motions_ = std::move(motions);
  motionOfSpecies_ = std::move(motionOfSpecies);
  heldMove_ = std::any_of(motions_.begin(), motions_.end(), [](const auto& m) { return m->moves(); });
  particles_.holdBySpecies(motionOfSpecies_);
  startHeldParticles(0);
  makeGhosts();
  buildNeighbourSearch();
  listValid_ = false;
  energy_.start = kineticEnergy() + potentialEnergy();
}

void Simulation::ensureForces() {
  if (forcesReady_) return;
  computeForces();  // forces at t = 0, needed by the first half kick
  forcesReady_ = true;
}

void Simulation::step() {
  ensureForces();
  const double dt = settings_.timeStep;
  const bool moved = kickAndDrift(dt);
  for (auto& w : walls_) w->advance(time_, dt);
  time_ += dt;
  ++step_;
  // Run-time boundaries and inserters act on the owned particles; a change drops the ghosts and the list
  // is rebuilt (the pairs' indices refer to the store as it was before the change: keep its ids).
  bool changed = false;
  // Only when the list is rebuilt anyway: a scene whose particles stay inside pays nothing per step.
  const auto& periodic = settings_.topology.periodic;
  const bool closedFace = !(periodic[0] && periodic[1] && periodic[2]);
  const bool checkDomain = moved && closedFace && settings_.outsideDomain != OutsideDomain::Warn;
  if (!runBoundaries_.empty() || !runInserters_.empty() || checkDomain || (protocol_ && protocol_->hasPending())) {
    idsBefore_ = particles_.id;
    changed = applyRunTimeChanges(dt, checkDomain);
  }
  if (changed || !listValid_ || moved)
    rebuildPairs(changed ? idsBefore_ : particles_.id);
  else
    updateGhosts();
  computeForces();
  kick(particles_, 0.5 * dt);  // the second half kick (integration.hpp)
  if (protocol_) protocol_->afterStep(*this);  // events that fire now act in the next step (protocol.hpp)
}

// The first half kick and the drift in one pass over the particles (the integration is memory-bound), which
// also watches for a non-finite state and for a particle that has moved half the skin since the list was built.
bool Simulation::kickAndDrift(double dt) {
  const bool haveReference = referencePosition_.size() == particles_.owned();
  DriftResult r = halfKickAndDrift(particles_, dt, haveReference ? referencePosition_.data() : nullptr);
  if (heldMove_) r.largestMoveSq = std::max(r.largestMoveSq, moveHeldParticles(dt));
  if (!std::isfinite(r.finiteSum)) {  // NaN or infinity anywhere makes the sum non-finite
    const double time = time_;
    const long step = step_;
    time_ += dt, ++step_;  // name the step in which it happened
    checkFinite();         // finds the particle (or nothing: a sum that overflowed)
    time_ = time, step_ = step;
  }
  // (skin/2)^2: until a particle has moved half the skin, no pair can have closed the skin
  return !haveReference || r.largestMoveSq > 0.25 * settings_.skin * settings_.skin;
}

void Simulation::startHeldParticles(std::uint64_t firstId) {
  for (std::size_t i = particles_.mobile(); i < particles_.owned(); ++i)
    if (particles_.id[i] >= firstId)
      motions_[static_cast<std::size_t>(particles_.motion[i])]->setVelocity(particles_, i, time_);
}

double Simulation::moveHeldParticles(double dt) {
  auto& p = particles_;
  for (auto& m : motions_) m->begin(time_, dt);
  const bool haveReference = referencePosition_.size() == p.owned();
  double largest = 0;
  for (std::size_t i = p.mobile(); i < p.owned(); ++i) {
    motions_[static_cast<std::size_t>(p.motion[i])]->move(p, i);
    if (haveReference) largest = std::max(largest, (p.position[i] - referencePosition_[i]).squaredNorm());
  }
  for (auto& m : motions_) m->end();
  return largest;
}

// The power a held particle takes from its contacts is F.v + T.w; its motion supplies the opposite.
void Simulation::bookHeldWork() {
  const auto& p = particles_;
  double power = 0;
  for (std::size_t i = p.mobile(); i < p.owned(); ++i)
    power -= p.force[i].dot(p.velocity[i]) + p.torque[i].dot(p.angularVelocity[i]);
  energy_.heldWork += settings_.timeStep * power;
}

void Simulation::setWallEnabled(std::size_t wall, bool on) {
  if (wallOn_.empty()) wallOn_.assign(walls_.size(), 1);
  wallOn_.at(wall) = on;
}

void Simulation::startWallMotion(std::size_t wall) { walls_.at(wall)->startMotion(time_); }

namespace {
void setSwitch(std::vector<char>& on, std::size_t count, std::size_t k, bool value) {
  if (on.empty()) on.assign(count, 1);
  on.at(k) = value;
}
}  // namespace

void Simulation::setBoundaryEnabled(std::size_t k, bool on) { setSwitch(boundaryOn_, runBoundaries_.size(), k, on); }
void Simulation::setInserterEnabled(std::size_t k, bool on) { setSwitch(inserterOn_, runInserters_.size(), k, on); }
void Simulation::setOutputEnabled(std::size_t k, bool on) { setSwitch(outputOn_, outputCount_, k, on); }

// The walls' velocities at this time follow at once (the contacts of this step see them); where they are
// follows from the next step's advance, which reads the new value.
void Simulation::setParameter(std::size_t k, double value) {
  parameters_->set(k, value);
  for (auto& w : walls_) w->refreshVelocity(time_);
}

void Simulation::setGravity(const Vec3& gravity) {
  const double before = potentialEnergy();
  settings_.gravity = gravity;
  energy_.gravitySwitch += potentialEnergy() - before;
}

void Simulation::updateGhosts() {
  auto& p = particles_;
  for (std::size_t g = p.owned(); g < p.size(); ++g) {
    const auto o = static_cast<std::size_t>(p.origin[g]);
    p.position[g] = p.position[o] + ghostShift_[g - p.owned()];
    p.velocity[g] = p.velocity[o];
    p.angularVelocity[g] = p.angularVelocity[o];
  }
}

std::unordered_map<std::uint64_t, ContactState> Simulation::touchingPairs(const std::vector<std::uint64_t>& ids) const {
  std::unordered_map<std::uint64_t, ContactState> kept;
  for (std::size_t k = 0; k < pairs_.size(); ++k)
    if (pairs_.touching[k])
      kept.emplace(ContactHistory::pairKey(ids[pairs_.first[k]], ids[pairs_.second[k]]), pairs_.state(k));
  return kept;
}

bool Simulation::applyRunTimeChanges(double dt, bool checkDomain) {
  std::size_t removedNow = checkDomain ? handleParticlesOutsideDomain() : 0, insertedNow = 0;
  if (protocol_ && protocol_->hasPending()) removedNow += protocol_->applyPending(*this);
  if (!runBoundaries_.empty()) {
    const double before = kineticEnergy() + potentialEnergy();
    std::size_t byBoundaries = 0;
    for (std::size_t k = 0; k < runBoundaries_.size(); ++k)
      if (boundaryEnabled(k)) byBoundaries += runBoundaries_[k]->duringRun(particles_, time_);
    if (byBoundaries > 0) energy_.removed += before - (kineticEnergy() + potentialEnergy());
    removedNow += byBoundaries;
  }
  // New particles are free at first, placed after the free ones (ParticleStore::addOwned); those of a held
  // species are then held, and bring no energy.
  const std::size_t first = particles_.mobile();
  for (std::size_t k = 0; k < runInserters_.size(); ++k)
    if (inserterEnabled(k)) insertedNow += runInserters_[k]->duringRun(particles_, time_ - dt, dt, rng_);
  bool holdSome = false;
  for (std::size_t i = first; i < particles_.mobile(); ++i) {
    if (!motionOfSpecies_.empty() && motionOfSpecies_[static_cast<std::size_t>(particles_.species[i])] != ParticleStore::kFree)
      holdSome = true;
    else
      energy_.inserted += mechanicalEnergy(i);
  }
  if (holdSome) {
    particles_.holdBySpecies(motionOfSpecies_);
    startHeldParticles(particles_.nextId() - insertedNow);  // the ones just made
  }
  removed_ += removedNow;
  inserted_ += insertedNow;
  return removedNow + insertedNow > 0;
}

namespace {
bool outsideOnAClosedAxis(const Vec3& x, const Box& domain, const Topology& topology) {
  for (int a = 0; a < 3; ++a)
    if (!topology.periodic[static_cast<std::size_t>(a)] && (x[a] < domain.min[a] || x[a] > domain.max[a])) return true;
  return false;
}
}  // namespace

std::size_t Simulation::handleParticlesOutsideDomain() {
  auto& p = particles_;
  std::size_t deleted = 0;
  for (std::size_t i = p.owned(); i-- > 0;) {
    if (!outsideOnAClosedAxis(p.position[i], settings_.domain, settings_.topology)) continue;
    if (settings_.outsideDomain == OutsideDomain::Stop) {
      std::ostringstream m;
      m << "particle " << p.id[i] << " left the domain at t = " << time_ << " s (step " << step_ << "): its centre is at ("
        << p.position[i].x() << ", " << p.position[i].y() << ", " << p.position[i].z() << ") m, the domain is ("
        << settings_.domain.min.x() << ", " << settings_.domain.min.y() << ", " << settings_.domain.min.z() << ") to ("
        << settings_.domain.max.x() << ", " << settings_.domain.max.y() << ", " << settings_.domain.max.z()
        << ") m; close the scene with walls, enlarge the domain, or set simulation.outside_domain to 'delete' or 'warn'";
      throw RunError(m.str());
    }
    energy_.removed += mechanicalEnergy(i);
    p.removeOwned(i);
    ++deleted;
  }
  leftDomain_ += deleted;
  return deleted;
}

std::size_t Simulation::outsideDomainNow() const {
  std::size_t n = 0;
  for (std::size_t i = 0; i < particles_.owned(); ++i)
    n += outsideOnAClosedAxis(particles_.position[i], settings_.domain, settings_.topology);
  return n;
}

void Simulation::rebuildPairs(const std::vector<std::uint64_t>& idsOfTheList) {
  const auto kept = touchingPairs(idsOfTheList);
  wrapPeriodic();
  sortByCell();
  makeGhosts();
  listPairs(kept);
}

void Simulation::listPairs(const std::unordered_map<std::uint64_t, ContactState>& kept) {
  auto& p = particles_;
  referencePosition_.assign(p.position.begin(), p.position.begin() + static_cast<std::ptrdiff_t>(p.owned()));
  buildNeighbourSearch();
  pairs_.clear();
  const double skin = settings_.skin;
  forEachCandidatePair([&](int a, int b) {
    ++candidatePairs_;
    std::size_t i = static_cast<std::size_t>(a), j = static_cast<std::size_t>(b);
    const double cutoff = p.radius[i] + p.radius[j] + reach_ + skin;
    if ((p.position[j] - p.position[i]).squaredNorm() >= cutoff * cutoff) return;
    if (p.isGhost(i) && p.isGhost(j)) return;
    if (p.isHeld(i) && p.isHeld(j)) return;  // neither is pushed: no force to compute
    if (p.isGhost(i)) std::swap(i, j);  // i is owned from here on
    std::uint32_t reaction = static_cast<std::uint32_t>(j);
    if (p.isGhost(j)) {
      const int origin = p.origin[j];
      if (origin >= 0) {
        // A periodic image of a particle on this rank. The image of the larger particle of a pair always
        // exists (makeGhosts); that of the smaller may too. Take the pair from the larger one's image, and
        // between equal radii (both images exist) from the smaller id.
        if (static_cast<std::size_t>(origin) == i) return;
        if (p.radius[j] < p.radius[i] || (p.radius[j] == p.radius[i] && p.id[i] > p.id[j])) return;
        reaction = static_cast<std::uint32_t>(origin);
      } else {
        reaction = PairList::kNoReaction;  // owned by another rank, which computes its own half
      }
    }
    pairs_.add(static_cast<std::uint32_t>(i), static_cast<std::uint32_t>(j), reaction);
  });
  pairs_.resetHistory();
  if (!kept.empty())
    for (std::size_t k = 0; k < pairs_.size(); ++k)
      if (const auto found = kept.find(ContactHistory::pairKey(p.id[pairs_.first[k]], p.id[pairs_.second[k]]));
          found != kept.end()) {
        pairs_.setState(k, found->second);
        pairs_.touching[k] = 1;
      }
  kernel_ = chooseKernel();  // the species present may have changed (insertion, removal)
  listValid_ = true;
  ++rebuilds_;
}

std::size_t Simulation::contactCount() const {
  std::size_t n = history_.size();
  for (auto t : pairs_.touching) n += t;
  return n;
}

void Simulation::wrapPeriodic() {
  const Vec3 lo = settings_.domain.min, size = settings_.domain.size();
  for (int a = 0; a < 3; ++a) {
    if (!settings_.topology.periodic[static_cast<std::size_t>(a)]) continue;
    for (std::size_t i = 0; i < particles_.owned(); ++i) {
      double& x = particles_.position[i][a];
      if (x < lo[a] || x >= lo[a] + size[a]) {
        const double shift = -size[a] * std::floor((x - lo[a]) / size[a]);
        x += shift;
        if (!particles_.isHeld(i)) energy_.wrapped -= particles_.mass(i) * settings_.gravity[a] * shift;
      }
    }
  }
}

void Simulation::sortByCell() {
  // Every few rebuilds (10 by default): the particles drift apart in memory slowly (a rebuild comes after a
  // tenth of a diameter of motion), and a sort moves every array once. The rule depends on the rebuild count
  // only, which checkpoints keep, so that a restarted run sorts when the straight one does.
  const std::uint64_t every = settings_.sortEveryRebuilds;
  if (every == 0 || rebuilds_ % every != 0 || particles_.owned() < 2) return;
  auto& p = particles_;
  double smallest = p.radius[0];
  for (std::size_t i = 1; i < p.owned(); ++i) smallest = std::min(smallest, p.radius[i]);
  auto order = cellOrder(p.position.data(), p.owned(), settings_.domain, 2 * smallest + reach_ + settings_.skin);
  if (p.mobile() < p.owned())  // the free particles first, each part in cell order
    std::stable_partition(order.begin(), order.end(), [&](std::uint32_t k) { return !p.isHeld(k); });
  p.permuteOwned(order);
}

void Simulation::makeGhosts() {
  auto& p = particles_;
  p.clearGhosts();
  ghostShift_.clear();
  ghostOrigin_.clear();
  // One-sided images: a particle is imaged when it is closer to a face than the farthest partner no larger
  // than itself can be listed (twice its radius, plus the reach and the skin). A pair across a face is then
  // always found from the image of its larger particle (which is within the pair's cutoff of the face), so
  // small particles are not imaged as far as the largest particle would need (B3: a sphere of 10 mm made
  // every small sphere within 10 mm of a face a ghost). listPairs takes each such pair once by the same rule.
  const double beyondTwiceRadius = reach_ + settings_.skin;
  const Vec3 lo = settings_.domain.min, hi = settings_.domain.max, size = settings_.domain.size();
  // Axis by axis, imaging earlier images too, so that edges and corners get their images. The images are
  // listed first and then added at once, so that the store grows to exactly the size it needs.
  for (int a = 0; a < 3; ++a) {
    if (!settings_.topology.periodic[static_cast<std::size_t>(a)]) continue;
    const std::size_t n = p.owned() + ghostOrigin_.size();
    for (std::size_t k = 0; k < n; ++k) {
      const std::uint32_t origin = k < p.owned() ? static_cast<std::uint32_t>(k) : ghostOrigin_[k - p.owned()];
      const Vec3 already = k < p.owned() ? Vec3::Zero() : ghostShift_[k - p.owned()];
      const double x = p.position[origin][a];  // images of earlier axes differ only in those axes
      const double zone = 2 * p.radius[origin] + beyondTwiceRadius;
      Vec3 shift = already;
      if (x < lo[a] + zone) {
        shift[a] = size[a];
        ghostOrigin_.push_back(origin);
        ghostShift_.push_back(shift);
      }
      if (x >= hi[a] - zone) {
        shift[a] = -size[a];
        ghostOrigin_.push_back(origin);
        ghostShift_.push_back(shift);
      }
    }
  }
  // Grow with some headroom, so that the next rebuilds (a few more ghosts) do not reallocate every array.
  const std::size_t needed = p.owned() + ghostOrigin_.size();
  if (p.position.capacity() < needed) p.reserve(needed + needed / 16);
  for (std::size_t g = 0; g < ghostOrigin_.size(); ++g) p.addImage(ghostOrigin_[g], ghostShift_[g]);
}

void Simulation::computeForces() {
  auto& p = particles_;
  if (!listValid_) {  // before the first step, or after the range grew
    const auto kept = touchingPairs(particles_.id);
    wrapPeriodic();
    sortByCell();
    makeGhosts();
    listPairs(kept);
  }
  resetForces(p, settings_.gravity);
  for (auto& w : walls_) w->force.setZero(), w->torque.setZero();
  records_.clear();
  if (settings_.energyAudit) tally_ = {};
  computePairForces();
  wallForces();
  if (heldMove_) bookHeldWork();
  if (settings_.energyAudit) ledger_.book(tally_);
  history_.dropEnded(step_);
  seedingOffsets_ = false;  // the initial overlaps are recorded (or there were none to record)
}

void Simulation::wallForces() {
  auto& p = particles_;
  std::vector<WallContact> found;
  for (std::size_t w = 0; w < walls_.size(); ++w) {
    Wall& wall = *walls_[w];
    if (!wallEnabled(w)) continue;
    for (std::size_t i = 0; i < p.mobile(); ++i) {  // held particles are not pushed by walls
      const PairLaw& law = laws_(p.species[i], wall.species());
      found.clear();
      wall.contacts(p.position[i], p.radius[i] + law.interactionDistance(), found);
      for (const WallContact& contact : found) {
        ContactGeometry c;
        c.normal = -contact.normal;  // from the particle towards the wall
        c.overlap = p.radius[i] - contact.distance;
        if (c.overlap > settings_.maxOverlapFraction * p.radius[i])
          tooDeep(p.id[i], "walls[" + std::to_string(w) + "]", c.overlap, p.radius[i]);
        c.leverI = p.radius[i] - 0.5 * std::max(c.overlap, 0.0);
        c.leverJ = 0;
        const Vec3 contactPoint = p.position[i] + c.leverI * c.normal;
        ContactState& state = history_.state(ContactHistory::wallKey(p.id[i], w, contact.feature), step_);
        if (settings_.offsetInitialOverlaps)  // the lever above keeps the true overlap
          c.overlap = beyondStartOffset(state.overlapOffset, c.overlap, seedingOffsets_);
        const Vec3 wallVelocity = wall.velocityAt(contactPoint);
        // Relative to the wall's rotation: a sphere turning with a drum does not roll on it.
        c.relativeAngularVelocity = p.angularVelocity[i] - wall.angularVelocity();
        c.relativeVelocity = p.velocity[i] - wallVelocity + c.leverI * p.angularVelocity[i].cross(c.normal);
        c.reducedMass = p.mass(i);
        c.reducedRadius = p.radius[i];
        const ContactResult r = settings_.energyAudit
                                    ? computeContact(law, c, state, settings_.timeStep, TallyContactEnergy{&tally_})
                                    : computeContact(law, c, state, settings_.timeStep);
        p.force[i] += r.force;
        p.torque[i] += r.torqueI;
        if (recording_) record(p.id[i], 0, static_cast<int>(w), contactPoint, c, r.force);
        // The wall's work: its surface velocity under the contact force, its spin under the couples it exerts
        // (rolling, torsion: -torqueJ acts on the particle, torqueJ on the wall).
        energy_.wallWork += settings_.timeStep * (r.force.dot(wallVelocity) - r.torqueJ.dot(wall.angularVelocity()));
        wall.force -= r.force;
        // The contact force's moment about the reference point, and the couples (rolling, torsion) that act on
        // the wall without a force (torqueJ: the wall is body j, with no lever arm).
        wall.torque -= (contactPoint - wall.reference()).cross(r.force);
        wall.torque += r.torqueJ;
      }
    }
  }
}

void Simulation::record(std::uint64_t first, std::uint64_t second, int wall, const Vec3& point,
                        const ContactGeometry& c, const Vec3& force) {
  const Vec3 normalForce = force.dot(c.normal) * c.normal;
  records_.push_back({first, second, wall, point, c.normal, c.overlap, 0.0, normalForce, force - normalForce});
}

void Simulation::tooDeep(std::uint64_t a, const std::string& other, double overlap, double radius) const {
  std::ostringstream m;
  m << "particle " << a << " and " << other << " overlap by " << overlap << " m (" << 100 * overlap / radius
    << "% of the radius, above the limit of " << 100 * settings_.maxOverlapFraction << "%) at t = " << time_
    << " (step " << step_ << "): the contact is too soft for this impact; raise the stiffness (or the Hertz "
    << "'design_speed'), or lower the speeds";
  throw RunError(m.str());
}

double Simulation::translationalEnergy() const {
  const auto& p = particles_;
  double e = 0;
  for (std::size_t i = 0; i < p.mobile(); ++i) e += 0.5 * p.velocity[i].squaredNorm() / p.invMass[i];
  return e;
}

double Simulation::potentialEnergy() const {
  double e = 0;
  for (std::size_t i = 0; i < particles_.mobile(); ++i)
    e -= particles_.mass(i) * settings_.gravity.dot(particles_.position[i]);
  return e;
}

double Simulation::mechanicalEnergy(std::size_t i) const {
  const auto& p = particles_;
  if (p.isHeld(i)) return 0;  // not part of the granular system's energy
  return 0.5 * p.mass(i) * p.velocity[i].squaredNorm() + 0.5 * p.angularVelocity[i].squaredNorm() / p.invInertia[i] -
         p.mass(i) * settings_.gravity.dot(p.position[i]);
}

double auditedBalanceError(const EnergyBalance& e, const ContactEnergyLedger& c) {
  return (e.now + c.stored() + c.dissipated()) -
         (e.start + c.storedAtStart + e.wallWork + e.heldWork + e.inserted - e.removed + e.wrapped + e.gravitySwitch);
}

EnergyBalance Simulation::energyBalance() const {
  EnergyBalance b = energy_;
  b.now = kineticEnergy() + potentialEnergy();
  return b;
}

double Simulation::rotationalEnergy() const {
  const auto& p = particles_;
  double e = 0;
  for (std::size_t i = 0; i < p.mobile(); ++i) e += 0.5 * p.angularVelocity[i].squaredNorm() / p.invInertia[i];
  return e;
}

void Simulation::checkFinite() const {
  const auto& p = particles_;
  for (std::size_t i = 0; i < p.owned(); ++i) {
    if (p.position[i].allFinite() && p.velocity[i].allFinite() && p.angularVelocity[i].allFinite()) continue;
    std::ostringstream m;
    m << "particle " << p.id[i] << " has a non-finite state at t = " << time_ << " (step " << step_
      << "): position (" << p.position[i].transpose() << "), velocity (" << p.velocity[i].transpose()
      << "); the time step may be too large for the contact stiffness";
    throw RunError(m.str());
  }
}

}  // namespace dpm

namespace dpm {

Simulation::Overlap Simulation::largestOverlap() const {
  const auto& p = particles_;
  Overlap worst;
  auto consider = [&](double depth, double radius, std::uint64_t a, std::uint64_t b, int wall) {
    if (depth / radius > worst.relative) worst = {depth / radius, depth, a, b, wall};
  };
  forEachCandidatePair([&](int a, int b) {
    const auto i = static_cast<std::size_t>(a), j = static_cast<std::size_t>(b);
    if ((p.isGhost(i) && p.isGhost(j)) || (p.isHeld(i) && p.isHeld(j))) return;  // held ones may overlap
    const double depth = p.radius[i] + p.radius[j] - (p.position[i] - p.position[j]).norm();
    if (depth > 0) consider(depth, std::min(p.radius[i], p.radius[j]), std::min(p.id[i], p.id[j]), std::max(p.id[i], p.id[j]), -1);
  });
  std::vector<WallContact> found;
  for (std::size_t w = 0; w < walls_.size(); ++w) {
    if (!wallEnabled(w)) continue;
    for (std::size_t i = 0; i < p.mobile(); ++i) {
      found.clear();
      walls_[w]->contacts(p.position[i], p.radius[i], found);
      for (const auto& contact : found)
        consider(p.radius[i] - contact.distance, p.radius[i], p.id[i], 0, static_cast<int>(w));
    }
  }
  return worst;
}

}  // namespace dpm
