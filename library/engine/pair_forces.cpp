// The force loop over the Verlet list, compiled once per slot set with a kernel of its own, and the choice
// among them (Simulation's members; the rest of the step is in simulation.cpp).
#include <algorithm>
#include <sstream>

#include "contact/contact_kernel.hpp"
#include "core/diagnostics.hpp"
#include "engine/simulation.hpp"

namespace dpm {

namespace {
// The slot sets with a compiled force kernel (the general one covers every other).
using LinearCoulombSlots = FixedSlots<NormalModel::LinearSpringDashpot, TangentialModel::LinearCoulomb>;
using LinearFrictionlessSlots = FixedSlots<NormalModel::LinearSpringDashpot, TangentialModel::None>;
using HertzMindlinSlots = FixedSlots<NormalModel::Hertz, TangentialModel::Mindlin>;
// Rolling resistance of the elastic-plastic kind (Iwashita-Oda, MercuryDPM's default): the fingering scenes.
using LinearCoulombRollingSlots =
    FixedSlots<NormalModel::LinearSpringDashpot, TangentialModel::LinearCoulomb, RollingModel::SpringDashpotSlider>;
}  // namespace

Simulation::Kernel Simulation::chooseKernel() const {
  if (settings_.generalContactKernel) return Kernel::General;
  const auto& p = particles_;
  std::vector<char> present(static_cast<std::size_t>(laws_.speciesCount()), 0);
  for (std::size_t i = 0; i < p.size(); ++i) present[static_cast<std::size_t>(p.species[i])] = 1;
  if (p.size() == 0) std::fill(present.begin(), present.end(), 1);  // (all to come: judge every law)
  // Two held species never meet in the pair list (listPairs skips held-held pairs): their law does not count.
  auto held = [&](int a) {
    return !motionOfSpecies_.empty() && motionOfSpecies_[static_cast<std::size_t>(a)] != ParticleStore::kFree;
  };
  auto all = [&](auto matches) {
    for (int a = 0; a < laws_.speciesCount(); ++a)
      for (int b = 0; b < laws_.speciesCount(); ++b)
        if (present[static_cast<std::size_t>(a)] && present[static_cast<std::size_t>(b)] && !(held(a) && held(b)) &&
            !matches(laws_(a, b)))
          return false;
    return true;
  };
  if (all(LinearCoulombSlots::matches)) return Kernel::LinearCoulomb;
  if (all(LinearFrictionlessSlots::matches)) return Kernel::LinearFrictionless;
  if (all(HertzMindlinSlots::matches)) return Kernel::HertzMindlin;
  if (all(LinearCoulombRollingSlots::matches)) return Kernel::LinearCoulombRolling;
  return Kernel::General;
}

std::string Simulation::contactKernelName() const {
  if (settings_.energyAudit) return "general, with the energy audit (asked for by an energy_balance output)";
  if (settings_.offsetInitialOverlaps) return "general, with the initial overlaps' offsets (simulation.initial_overlap)";
  switch (chooseKernel()) {
    case Kernel::LinearCoulomb: return "compiled for linear spring-dashpot + Coulomb friction";
    case Kernel::LinearFrictionless: return "compiled for linear spring-dashpot without friction";
    case Kernel::HertzMindlin: return "compiled for Hertz + Mindlin";
    case Kernel::LinearCoulombRolling:
      return "compiled for linear spring-dashpot + Coulomb friction + spring-dashpot-slider rolling resistance";
    case Kernel::General: break;
  }
  return settings_.generalContactKernel ? "general (asked for)" : "general (no compiled kernel for this slot set)";
}

void Simulation::computePairForces() {
  // The audit tallies every contact's stored and dissipated energy (contact_energy.hpp): general kernel only.
  if (settings_.energyAudit) return pairForces<AnySlots, TallyContactEnergy, true>(TallyContactEnergy{&tally_});
  if (settings_.offsetInitialOverlaps) return pairForces<AnySlots, NoAudit, true>();
  switch (kernel_) {
    case Kernel::LinearCoulomb: return pairForces<LinearCoulombSlots>();
    case Kernel::LinearFrictionless: return pairForces<LinearFrictionlessSlots>();
    case Kernel::HertzMindlin: return pairForces<HertzMindlinSlots>();
    case Kernel::LinearCoulombRolling: return pairForces<LinearCoulombRollingSlots>();
    case Kernel::General: return pairForces<AnySlots>();
  }
}

// The arrays are read through restrict-qualified pointers, so that the stores of the forces do not make the
// compiler reload every array's address for the next pair (as in integration.cpp).
template <class Slots, class Audit, bool kOffsets>
void Simulation::pairForces(Audit audit) {
  auto& p = particles_;
  const double* __restrict x = flatData(p.position);
  const double* __restrict v = flatData(p.velocity);
  const double* __restrict w = flatData(p.angularVelocity);
  double* __restrict f = flatData(p.force);
  double* __restrict t = flatData(p.torque);
  const double* __restrict radius = p.radius.data();
  const double* __restrict invMass = p.invMass.data();
  const int* __restrict species = p.species.data();
  const std::uint64_t* __restrict id = p.id.data();
  const std::uint32_t* __restrict first = pairs_.first.data();
  const std::uint32_t* __restrict second = pairs_.second.data();
  const std::uint32_t* __restrict reactionTo = pairs_.reactionTo.data();
  std::uint8_t* __restrict touching = pairs_.touching.data();
  Vec3* __restrict sliding = pairs_.sliding();
  Vec3* __restrict rolling = pairs_.rolling();
  double* __restrict twist = pairs_.twist();
  // Initial overlaps (simulation.initial_overlap), or nullptr.
  double* __restrict offset = kOffsets ? pairs_.offsets() : nullptr;
  const bool spin = Slots::kMaySpin && pairs_.keepsSpinHistory();
  const double dt = settings_.timeStep;
  using CVec = Eigen::Map<const Vec3>;
  using MVec = Eigen::Map<Vec3>;
  const std::size_t pairCount = pairs_.size();
  // Without adhesion anywhere in the scene a pair's law is not needed to know that it does not touch (most
  // listed pairs in a gas): the law is read only for the pairs in contact.
  const bool anyReach = reach_ > 0;
  for (std::size_t k = 0; k < pairCount; ++k) {
    const std::size_t i = first[k], j = second[k];
    const Vec3 d = CVec(x + 3 * j) - CVec(x + 3 * i);
    const double sum = radius[i] + radius[j];
    const double distanceSquared = d.squaredNorm();
    const PairLaw* law = nullptr;
    double reach = sum;
    if (anyReach) law = &laws_(species[i], species[j]), reach += interactionDistance<Slots>(*law);
    if (distanceSquared >= reach * reach) {
      if (touching[k]) {  // the contact ended
        sliding[k].setZero();
        if (spin) rolling[k].setZero(), twist[k] = 0;
        if constexpr (kOffsets)
          if (offset) offset[k] = 0;
        touching[k] = 0;
      }
      continue;
    }
    touching[k] = 1;
    if (!law) law = &laws_(species[i], species[j]);
    const double distance = std::sqrt(distanceSquared);
    if (distance == 0) {
      std::ostringstream m;
      m << "particles " << id[i] << " and " << id[j] << " are at the same position at t = " << time_;
      throw RunError(m.str());
    }
    ContactGeometry c;
    c.normal = d / distance;
    c.overlap = sum - distance;
    const double smaller = std::min(radius[i], radius[j]);
    if (c.overlap > settings_.maxOverlapFraction * smaller)
      tooDeep(id[i], "particle " + std::to_string(id[j]), c.overlap, smaller);
    const double halfOverlap = 0.5 * std::max(c.overlap, 0.0);
    c.leverI = radius[i] - halfOverlap;
    c.leverJ = radius[j] - halfOverlap;
    const CVec wi(w + 3 * i), wj(w + 3 * j);
    c.relativeAngularVelocity = wi - wj;
    c.relativeVelocity = CVec(v + 3 * i) - CVec(v + 3 * j) + (c.leverI * wi + c.leverJ * wj).cross(c.normal);
    if constexpr (kOffsets)  // the law sees the overlap beyond the start's (simulation.hpp)
      if (offset) c.overlap = beyondStartOffset(offset[k], c.overlap, seedingOffsets_);
    if (needsReducedMass<Slots>(*law)) c.reducedMass = 1.0 / (invMass[i] + invMass[j]);
    if (needsReducedRadius<Slots>(*law)) c.reducedRadius = radius[i] * radius[j] / sum;
    // The state is stored as seen from the smaller id; seen from the other body only the sliding spring
    // changes sign (the rolling and twist measures are symmetric in i and j).
    const double sign = id[i] > id[j] ? -1.0 : 1.0;
    ContactState stored;
    stored.sliding = sign * sliding[k];
    if (spin) stored.rolling = rolling[k], stored.twist = twist[k];
    if constexpr (Audit::kOn) audit.weight = reactionTo[k] == PairList::kNoReaction ? 0.5 : 1.0;
    const ContactResult r = computeContact<Slots>(*law, c, stored, dt, audit);
    sliding[k] = sign * stored.sliding;
    if (spin) rolling[k] = stored.rolling, twist[k] = stored.twist;
    MVec(f + 3 * i) += r.force;
    MVec(t + 3 * i) += r.torqueI;
    if (recording_) {
      record(id[i], id[j], -1, CVec(x + 3 * i) + c.leverI * c.normal, c, r.force);
      if constexpr (kOffsets)
        if (offset) records_.back().startOffset = offset[k];
    }
    if (const std::size_t o = reactionTo[k]; o != PairList::kNoReaction) {
      MVec(f + 3 * o) -= r.force;
      MVec(t + 3 * o) += r.torqueJ;
    }
  }
}

}  // namespace dpm
