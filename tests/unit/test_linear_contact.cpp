#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "contact/linear_contact.hpp"

using namespace dpm;

namespace {
PairLaw benchLaw() {  // the BENCH.md material
  PairLaw law;
  law.normalStiffness = 2500;
  law.normalDamping = 5.73e-3;
  law.tangentialStiffness = 714.3;
  law.friction = 0.5;
  law.hasTangential = true;
  return law;
}
}  // namespace

TEST(LinearContact, NormalForceIsSpringPlusDashpot) {
  const PairLaw law = benchLaw();
  const Vec3 n(0, 0, 1);  // from i to j
  Vec3 spring = Vec3::Zero();
  // i moves towards j at 0.2 m/s: the overlap grows at 0.2 m/s.
  const auto r = linearContact(law, n, 1e-5, Vec3(0, 0, 0.2), spring, 1e-6);
  const double expected = 2500 * 1e-5 + 5.73e-3 * 0.2;
  EXPECT_DOUBLE_EQ(r.normalForce, expected);
  EXPECT_DOUBLE_EQ(r.force.z(), -expected);  // pushes i away from j
  EXPECT_DOUBLE_EQ(r.force.x(), 0);
}

TEST(LinearContact, TangentialSpringStretchesWithSlidingVelocity) {
  const PairLaw law = benchLaw();
  const Vec3 n(0, 0, 1);
  Vec3 spring = Vec3::Zero();
  const double dt = 1e-6;
  const auto r = linearContact(law, n, 1e-4, Vec3(0.01, 0, 0), spring, dt);
  EXPECT_DOUBLE_EQ(spring.x(), 0.01 * dt);
  EXPECT_DOUBLE_EQ(r.tangentialForce.x(), -714.3 * 0.01 * dt);  // opposes sliding, below the Coulomb limit
}

TEST(LinearContact, CoulombLimitCapsTheTangentialForce) {
  const PairLaw law = benchLaw();
  const Vec3 n(0, 0, 1);
  Vec3 spring(1e-3, 0, 0);  // far beyond the limit
  const auto r = linearContact(law, n, 1e-5, Vec3::Zero(), spring, 1e-6);
  const double limit = 0.5 * 2500 * 1e-5;
  EXPECT_NEAR(r.tangentialForce.norm(), limit, 1e-15);
  EXPECT_LT(r.tangentialForce.x(), 0);
  // The spring is shortened to what the limit allows, so that unloading does not snap back.
  EXPECT_NEAR(spring.x(), limit / 714.3, 1e-18);
}

TEST(LinearContact, SpringIsRotatedIntoTheTangentPlane) {
  const PairLaw law = benchLaw();
  Vec3 spring(1e-7, 0, 1e-7);  // has a normal component after the contact rotated
  linearContact(law, Vec3(0, 0, 1), 1e-4, Vec3::Zero(), spring, 1e-6);
  EXPECT_NEAR(spring.z(), 0, 1e-20);
  EXPECT_NEAR(spring.norm(), std::sqrt(2.0) * 1e-7, 1e-20);  // length kept
}

TEST(LinearContact, FrictionlessLawHasNoTangentialForce) {
  PairLaw law = benchLaw();
  law.hasTangential = false;
  Vec3 spring = Vec3::Zero();
  const auto r = linearContact(law, Vec3(1, 0, 0), 1e-5, Vec3(0, 1, 0), spring, 1e-6);
  EXPECT_EQ(r.tangentialForce, Vec3::Zero());
  EXPECT_EQ(spring, Vec3::Zero());
}

TEST(PairLaw, ContactDurationOfTheBenchMaterial) {
  // BENCH.md: m = 1.309e-6 kg, reduced mass m/2, t_c = 5.10e-5 s.
  const double m = 2500 * 4.0 / 3.0 * std::numbers::pi * std::pow(0.5e-3, 3);
  EXPECT_NEAR(benchLaw().contactDuration(m / 2), 5.10e-5, 0.01e-5);
}
