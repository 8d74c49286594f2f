#pragma once
// The force and torques of one contact under a PairLaw. Header-only so that the pair loop inlines it.
//
// Conventions: `normal` is the unit vector from body i towards body j; `overlap` is positive in contact
// (negative within the adhesion range); velocities and angular velocities are those of the two bodies
// (a wall has its surface velocity and no spin); the lever arms are from each centre to the contact point.
// Returns the force on i (j gets minus it) and the torques on i and j.
#include <cmath>

#include "contact/pair_law.hpp"
#include "core/vec.hpp"

namespace dpm {

// What a contact remembers from step to step.
struct ContactState {
  Vec3 sliding = Vec3::Zero();  // tangential spring: displacement of i relative to j at the contact
  Vec3 rolling = Vec3::Zero();  // rolling spring
  double twist = 0;             // torsion spring [rad]
};

struct ContactGeometry {
  Vec3 normal;
  double overlap;
  Vec3 relativeVelocity;         // of i's contact point relative to j's
  Vec3 relativeAngularVelocity;  // omega_i - omega_j
  double leverI, leverJ;         // centre to contact point
  double reducedMass, reducedRadius;
};

struct ContactResult {
  Vec3 force;                    // on i
  Vec3 torqueI, torqueJ;
  double normalForce;            // along -normal on i, positive = repulsive
};

namespace detail {
// Keeps a spring in the current tangent plane (the contact rotates), preserving its length.
inline void rotateIntoTangentPlane(Vec3& spring, const Vec3& n) {
  const double length = spring.norm();
  spring -= spring.dot(n) * n;
  const double projected = spring.norm();
  if (projected > 0) spring *= length / projected;
}

// A spring-dashpot-slider: returns the force -k s - g v, capped at `limit`; a capped spring is shortened
// to what the limit allows, so that unloading does not snap back.
inline Vec3 springSlider(Vec3& spring, const Vec3& velocity, double k, double g, double limit, double dt) {
  spring += velocity * dt;
  Vec3 f = -k * spring - g * velocity;
  const double size = f.norm();
  if (size > limit) {
    f *= limit / size;
    spring = k > 0 ? Vec3(-(f + g * velocity) / k) : Vec3::Zero();
  }
  return f;
}
}  // namespace detail

inline ContactResult computeContact(const PairLaw& law, const ContactGeometry& c, ContactState& state, double dt) {
  const Vec3& n = c.normal;
  const double overlapRate = c.relativeVelocity.dot(n);
  double fn = 0;        // elastic + dissipative normal force (positive = repulsive)
  double kTangent = 0;  // current tangential stiffness
  if (c.overlap > 0) {
    if (law.normal == NormalModel::LinearSpringDashpot) {
      const double k = law.perReducedMass ? law.normalStiffness * c.reducedMass : law.normalStiffness;
      const double g = law.perReducedMass ? law.normalDamping * c.reducedMass : law.normalDamping;
      fn = k * c.overlap + g * overlapRate;
    } else {
      const double root = std::sqrt(c.reducedRadius * c.overlap);
      const double kn = 2 * law.effectiveModulus * root;  // dF/d(overlap)
      // Tsuji's fit alpha(e) belongs to eta = alpha sqrt(m* K sqrt(overlap)) with K = (8/3) E* sqrt(R*), i.e.
      // (4/3) kn; with kn itself the measured restitution comes out 0.05 too high (validation/hertz_chung_ooi).
      fn = (2.0 / 3.0) * kn * c.overlap + law.tsujiAlpha * std::sqrt(4.0 / 3.0 * c.reducedMass * kn) * overlapRate;
    }
    if (law.tangential == TangentialModel::LinearCoulomb) kTangent = law.tangentialStiffness;
    if (law.tangential == TangentialModel::Mindlin)
      kTangent = 8 * law.effectiveShearModulus * std::sqrt(c.reducedRadius * c.overlap);
  }
  double adhesion = 0;
  if (law.adhesion == AdhesionModel::LinearReversible)
    adhesion = c.overlap > 0 ? law.adhesionForce
                             : std::max(0.0, law.adhesionForce + law.adhesionStiffness * c.overlap);
  ContactResult r{-(fn - adhesion) * n, Vec3::Zero(), Vec3::Zero(), fn - adhesion};
  if (c.overlap <= 0) return r;  // in adhesion range only: no friction, no rolling, no torsion
  const double limitScale = std::abs(fn);

  if (law.tangential != TangentialModel::None) {
    detail::rotateIntoTangentPlane(state.sliding, n);
    const Vec3 tangentialVelocity = c.relativeVelocity - overlapRate * n;
    const Vec3 ft = detail::springSlider(state.sliding, tangentialVelocity, kTangent, 0, law.friction * limitScale, dt);
    r.force += ft;
    const Vec3 nxFt = n.cross(ft);
    r.torqueI += c.leverI * nxFt;
    r.torqueJ += c.leverJ * nxFt;
  }
  if (law.rolling == RollingModel::SpringDashpotSlider) {
    detail::rotateIntoTangentPlane(state.rolling, n);
    const Vec3 rollingVelocity = c.reducedRadius * c.relativeAngularVelocity.cross(n);
    const Vec3 fr = detail::springSlider(state.rolling, rollingVelocity - rollingVelocity.dot(n) * n,
                                         law.rollingStiffness, law.rollingDamping, law.rollingFriction * limitScale, dt);
    const Vec3 torque = c.reducedRadius * n.cross(fr);
    r.torqueI += torque;
    r.torqueJ -= torque;
  }
  if (law.rolling == RollingModel::ConstantTorque) {
    Vec3 rollingVelocity = c.reducedRadius * c.relativeAngularVelocity.cross(n);
    rollingVelocity -= rollingVelocity.dot(n) * n;
    const double speed = std::max(rollingVelocity.norm(), law.rollingRegularisation);
    const Vec3 fr = (-law.rollingFriction * limitScale / speed) * rollingVelocity;
    const Vec3 torque = c.reducedRadius * n.cross(fr);
    r.torqueI += torque;
    r.torqueJ -= torque;
  }
  if (law.torsion == TorsionModel::SpringDashpotSlider) {
    const double spin = c.relativeAngularVelocity.dot(n);
    state.twist += spin * dt;
    double m = -law.torsionStiffness * state.twist - law.torsionDamping * spin;
    const double limit = law.torsionFriction * c.reducedRadius * limitScale;
    if (std::abs(m) > limit) {
      m = std::copysign(limit, m);
      state.twist = law.torsionStiffness > 0 ? -(m + law.torsionDamping * spin) / law.torsionStiffness : 0;
    }
    r.torqueI += m * n;
    r.torqueJ -= m * n;
  }
  return r;
}

}  // namespace dpm
