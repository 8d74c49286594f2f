#pragma once
// The force of one contact under a PairLaw. Header-only so that the pair loop inlines it.
//
// Conventions: `normal` is the unit vector from surface i towards surface j; `relativeVelocity` is the
// velocity of i's contact point relative to j's; `spring` is the tangential spring (displacement of i
// relative to j), carried from step to step in the contact history. Returns the force on i; j gets
// minus that force.
#include "contact/pair_law.hpp"
#include "core/vec.hpp"

namespace dpm {

struct ContactResult {
  Vec3 force;             // on i
  Vec3 tangentialForce;   // on i, the part that makes torque
  double normalForce;     // signed magnitude along -normal (positive = repulsive)
};

inline ContactResult linearContact(const PairLaw& law, const Vec3& normal, double overlap,
                                   const Vec3& relativeVelocity, Vec3& spring, double dt) {
  const double overlapRate = relativeVelocity.dot(normal);
  const double fn = law.normalStiffness * overlap + law.normalDamping * overlapRate;
  ContactResult r{-fn * normal, Vec3::Zero(), fn};
  if (!law.hasTangential) return r;

  // Keep the spring in the current tangent plane (the contact rotates), preserving its length.
  const double length = spring.norm();
  spring -= spring.dot(normal) * normal;
  const double projected = spring.norm();
  if (projected > 0) spring *= length / projected;

  const Vec3 tangentialVelocity = relativeVelocity - overlapRate * normal;
  spring += tangentialVelocity * dt;
  Vec3 ft = -law.tangentialStiffness * spring;
  const double limit = law.friction * std::abs(fn);
  const double ftNorm = ft.norm();
  if (ftNorm > limit) {  // sliding: the spring is stretched only as far as friction allows
    ft *= limit / ftNorm;
    spring = -ft / law.tangentialStiffness;
  }
  r.force += ft;
  r.tangentialForce = ft;
  return r;
}

}  // namespace dpm
