#pragma once
// The force and torques of one contact under a PairLaw. Header-only so that the pair loop inlines it.
//
// Conventions: `normal` is the unit vector from body i towards body j; `overlap` is positive in contact
// (negative within the adhesion range); velocities and angular velocities are those of the two bodies
// (a wall has its surface velocity and no spin); the lever arms are from each centre to the contact point.
// Returns the force on i (j gets minus it) and the torques on i and j.
#include <algorithm>
#include <cmath>

#include "contact/contact_energy.hpp"
#include "contact/pair_law.hpp"
#include "core/vec.hpp"

namespace dpm {

// What a contact remembers from step to step.
struct ContactState {
  Vec3 sliding = Vec3::Zero();  // tangential spring: displacement of i relative to j at the contact
  Vec3 rolling = Vec3::Zero();  // rolling spring
  double twist = 0;             // torsion spring [rad]
  // simulation.initial_overlap: the part of the overlap at the start that the normal force does not count. It
  // follows the overlap down as the contact opens and never grows (startOffset below); not read by the kernel.
  double overlapOffset = 0;
};

// The overlap a law sees when the contact keeps the start's overlap as an offset: the offset is the start's
// overlap (`seeding`: the first force computation) and then min(offset, overlap), so that it never pushes.
inline double beyondStartOffset(double& offset, double overlap, bool seeding) {
  const double depth = std::max(overlap, 0.0);
  offset = seeding ? depth : std::min(offset, depth);
  return overlap - offset;
}

struct ContactGeometry {
  Vec3 normal;
  double overlap;
  Vec3 relativeVelocity;         // of i's contact point relative to j's
  Vec3 relativeAngularVelocity;  // omega_i - omega_j
  double leverI, leverJ;         // centre to contact point
  double reducedMass = 0, reducedRadius = 0;  // filled in where the law needs them (needsReduced...)
};

struct ContactResult {
  Vec3 force;                    // on i
  Vec3 torqueI, torqueJ;
  double normalForce;            // along -normal on i, positive = repulsive
};

// Which slots a contact law has. `AnySlots` reads them from the law for every contact (any scene);
// `FixedSlots` fixes them at compile time, so that a kernel made for a scene's one slot set has no branch,
// and computes nothing, for the slots it does not use. Both give the same numbers, bit for bit.
struct AnySlots {
  static NormalModel normal(const PairLaw& l) { return l.normal; }
  static TangentialModel tangential(const PairLaw& l) { return l.tangential; }
  static RollingModel rolling(const PairLaw& l) { return l.rolling; }
  static TorsionModel torsion(const PairLaw& l) { return l.torsion; }
  static AdhesionModel adhesion(const PairLaw& l) { return l.adhesion; }
  static constexpr bool kMaySpin = true;  // rolling or twist springs may be stored
};

template <NormalModel N, TangentialModel T, RollingModel R = RollingModel::None, TorsionModel O = TorsionModel::None,
          AdhesionModel A = AdhesionModel::None>
struct FixedSlots {
  static constexpr NormalModel normal(const PairLaw&) { return N; }
  static constexpr TangentialModel tangential(const PairLaw&) { return T; }
  static constexpr RollingModel rolling(const PairLaw&) { return R; }
  static constexpr TorsionModel torsion(const PairLaw&) { return O; }
  static constexpr AdhesionModel adhesion(const PairLaw&) { return A; }
  static constexpr bool kMaySpin = R == RollingModel::SpringDashpotSlider || O == TorsionModel::SpringDashpotSlider;
  static bool matches(const PairLaw& l) {
    return l.normal == N && l.tangential == T && l.rolling == R && l.torsion == O && l.adhesion == A;
  }
};

// Largest surface separation at which the pair interacts.
template <class Slots>
double interactionDistance(const PairLaw& law) {
  return Slots::adhesion(law) == AdhesionModel::LinearReversible ? law.interactionDistance() : 0.0;
}

// Whether the kernel reads the contact's reduced mass or reduced radius: each costs the pair loop a
// division per contact, which the linear law with given coefficients does not need.
template <class Slots>
bool needsReducedMass(const PairLaw& law) {
  return Slots::normal(law) == NormalModel::Hertz || law.perReducedMass;
}
template <class Slots>
bool needsReducedRadius(const PairLaw& law) {
  return Slots::normal(law) == NormalModel::Hertz || Slots::tangential(law) == TangentialModel::Mindlin ||
         Slots::rolling(law) != RollingModel::None || Slots::torsion(law) != TorsionModel::None;
}

namespace detail {
// Keeps a spring in the current tangent plane (the contact rotates), preserving its length.
inline void rotateIntoTangentPlane(Vec3& spring, const Vec3& n) {
  const double lengthSquared = spring.squaredNorm();
  if (lengthSquared == 0) return;  // a new contact: nothing to rotate
  spring -= spring.dot(n) * n;
  const double projectedSquared = spring.squaredNorm();
  if (projectedSquared > 0) spring *= std::sqrt(lengthSquared / projectedSquared);
}

// A spring-dashpot-slider: returns the force -k s - g v, capped at `limit`; a capped spring is shortened
// to what the limit allows, so that unloading does not snap back.
inline Vec3 springSlider(Vec3& spring, const Vec3& velocity, double k, double g, double limit, double dt) {
  spring += velocity * dt;
  Vec3 f = -k * spring - g * velocity;
  const double sizeSquared = f.squaredNorm();
  if (sizeSquared > limit * limit) {  // sliding (a root only then)
    f *= limit / std::sqrt(sizeSquared);
    spring = k > 0 ? Vec3(-(f + g * velocity) / k) : Vec3::Zero();
  }
  return f;
}

// The audit of one spring-dashpot-slider (contact_energy.hpp). The force it leaves, -k s - g v (s the spring
// after the step, capped or not), does work (k s.v + g v^2) dt on the relative motion v dt; what of it the
// spring does not store is lost: lost = work - (stored - carried). Sliding, that is the Coulomb |F| |v| dt
// exactly; sticking, the explicit spring update's (k/2) v^2 dt^2. `before` is the spring going into the step
// (in the current tangent plane), `springDotVelocity` = s.v after the step.
inline void tallySpring(SpringTally& s, double weight, double k, double g, double squaredBefore, double squaredAfter,
                        double springDotVelocity, double squaredSpeed, double dt) {
  const double carried = 0.5 * k * squaredBefore, stored = 0.5 * k * squaredAfter;
  s.carried += weight * carried;
  s.lost += weight * ((k * springDotVelocity + g * squaredSpeed) * dt - (stored - carried));
  s.stored += weight * stored;
}
}  // namespace detail

// `audit` (contact_energy.hpp) tallies what the contact stores and dissipates; with NoAudit that code is not compiled.
template <class Slots = AnySlots, class Audit = NoAudit>
// Always inlined: out of line, the general pair loop passed the geometry and result through memory (+10% on B1).
[[gnu::always_inline]] inline ContactResult computeContact(const PairLaw& law, const ContactGeometry& c, ContactState& state,
                                                           double dt, Audit audit = {}) {
  const Vec3& n = c.normal;
  const double overlapRate = c.relativeVelocity.dot(n);
  double fn = 0;        // elastic + dissipative normal force (positive = repulsive)
  double kTangent = 0;  // current tangential stiffness
  if (c.overlap > 0) {
    if (Slots::normal(law) == NormalModel::LinearSpringDashpot) {
      const double k = law.perReducedMass ? law.normalStiffness * c.reducedMass : law.normalStiffness;
      const double g = law.perReducedMass ? law.normalDamping * c.reducedMass : law.normalDamping;
      const double elastic = k * c.overlap;
      fn = std::max(elastic + g * overlapRate, law.normalForceFloor);
      if constexpr (Audit::kOn) {  // the dashpot's power, or what the clamp takes of the spring's
        audit.tally->normalStored += audit.weight * 0.5 * elastic * c.overlap;
        audit.tally->normalLost += audit.weight * (fn - elastic) * overlapRate * dt;
      }
    } else {
      const double root = std::sqrt(c.reducedRadius * c.overlap);
      const double kn = 2 * law.effectiveModulus * root;  // dF/d(overlap)
      // Tsuji's fit alpha(e) belongs to eta = alpha sqrt(m* K sqrt(overlap)) with K = (8/3) E* sqrt(R*), i.e.
      // (4/3) kn; with kn itself the measured restitution comes out 0.05 too high (validation/hertz_chung_ooi).
      const double eta = law.tsujiAlpha * std::sqrt(4.0 / 3.0 * c.reducedMass * kn);
      const double elastic = (2.0 / 3.0) * kn * c.overlap;
      fn = std::max(elastic + eta * overlapRate, law.normalForceFloor);
      if constexpr (Audit::kOn) {  // Hertz's potential (8/15) E* sqrt(R*) d^(5/2), from the law's modulus
        audit.tally->normalStored += audit.weight * (8.0 / 15.0) * law.effectiveModulus * std::sqrt(c.reducedRadius) *
                                     c.overlap * c.overlap * std::sqrt(c.overlap);
        audit.tally->normalLost += audit.weight * (fn - elastic) * overlapRate * dt;
      }
    }
    if (Slots::tangential(law) == TangentialModel::LinearCoulomb) kTangent = law.tangentialStiffness;
    if (Slots::tangential(law) == TangentialModel::Mindlin)
      kTangent = 8 * law.effectiveShearModulus * std::sqrt(c.reducedRadius * c.overlap);
  }
  double adhesion = 0;
  if (Slots::adhesion(law) == AdhesionModel::LinearReversible)
    adhesion = c.overlap > 0 ? law.adhesionForce
                             : std::max(0.0, law.adhesionForce + law.adhesionStiffness * c.overlap);
  if constexpr (Audit::kOn)
    if (Slots::adhesion(law) == AdhesionModel::LinearReversible)
      audit.tally->adhesionStored += audit.weight * adhesionPotential(law.adhesionForce, law.adhesionStiffness, c.overlap);
  ContactResult r{-(fn - adhesion) * n, Vec3::Zero(), Vec3::Zero(), fn - adhesion};
  if (c.overlap <= 0) return r;  // in adhesion range only: no friction, no rolling, no torsion
  const double limitScale = std::abs(fn);

  if (Slots::tangential(law) != TangentialModel::None) {
    detail::rotateIntoTangentPlane(state.sliding, n);
    const Vec3 tangentialVelocity = c.relativeVelocity - overlapRate * n;
    [[maybe_unused]] const Vec3 before = state.sliding;
    const Vec3 ft = detail::springSlider(state.sliding, tangentialVelocity, kTangent, 0, law.friction * limitScale, dt);
    if constexpr (Audit::kOn)
      detail::tallySpring(audit.tally->tangential, audit.weight, kTangent, 0, before.squaredNorm(),
                          state.sliding.squaredNorm(), state.sliding.dot(tangentialVelocity), 0, dt);
    r.force += ft;
    const Vec3 nxFt = n.cross(ft);
    r.torqueI += c.leverI * nxFt;
    r.torqueJ += c.leverJ * nxFt;
  }
  if (Slots::rolling(law) == RollingModel::SpringDashpotSlider) {
    detail::rotateIntoTangentPlane(state.rolling, n);
    Vec3 rollingVelocity = c.reducedRadius * c.relativeAngularVelocity.cross(n);
    rollingVelocity -= rollingVelocity.dot(n) * n;
    [[maybe_unused]] const Vec3 before = state.rolling;
    const Vec3 fr = detail::springSlider(state.rolling, rollingVelocity, law.rollingStiffness, law.rollingDamping,
                                         law.rollingFriction * limitScale, dt);
    if constexpr (Audit::kOn)
      detail::tallySpring(audit.tally->rolling, audit.weight, law.rollingStiffness, law.rollingDamping,
                          before.squaredNorm(), state.rolling.squaredNorm(), state.rolling.dot(rollingVelocity),
                          rollingVelocity.squaredNorm(), dt);
    const Vec3 torque = c.reducedRadius * n.cross(fr);
    r.torqueI += torque;
    r.torqueJ -= torque;
  }
  if (Slots::rolling(law) == RollingModel::ConstantTorque) {
    Vec3 rollingVelocity = c.reducedRadius * c.relativeAngularVelocity.cross(n);
    rollingVelocity -= rollingVelocity.dot(n) * n;
    const double speed = std::max(rollingVelocity.norm(), law.rollingRegularisation);
    const Vec3 fr = (-law.rollingFriction * limitScale / speed) * rollingVelocity;
    if constexpr (Audit::kOn) audit.tally->rolling.lost -= audit.weight * fr.dot(rollingVelocity) * dt;
    const Vec3 torque = c.reducedRadius * n.cross(fr);
    r.torqueI += torque;
    r.torqueJ -= torque;
  }
  if (Slots::torsion(law) == TorsionModel::SpringDashpotSlider) {
    const double spin = c.relativeAngularVelocity.dot(n);
    [[maybe_unused]] const double before = state.twist;
    state.twist += spin * dt;
    double m = -law.torsionStiffness * state.twist - law.torsionDamping * spin;
    const double limit = law.torsionFriction * c.reducedRadius * limitScale;
    if (std::abs(m) > limit) {
      m = std::copysign(limit, m);
      state.twist = law.torsionStiffness > 0 ? -(m + law.torsionDamping * spin) / law.torsionStiffness : 0;
    }
    if constexpr (Audit::kOn)
      detail::tallySpring(audit.tally->torsion, audit.weight, law.torsionStiffness, law.torsionDamping, before * before,
                          state.twist * state.twist, state.twist * spin, spin * spin, dt);
    r.torqueI += m * n;
    r.torqueJ -= m * n;
  }
  return r;
}

}  // namespace dpm
