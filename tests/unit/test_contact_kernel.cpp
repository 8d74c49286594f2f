// The contact kernel against the formulas of each slot.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "contact/contact_kernel.hpp"

using namespace dpm;

namespace {
PairLaw benchLaw() {  // the BENCH.md material
  PairLaw law;
  law.normalStiffness = 2500;
  law.normalDamping = 5.73e-3;
  law.tangential = TangentialModel::LinearCoulomb;
  law.tangentialStiffness = 714.3;
  law.friction = 0.5;
  return law;
}

ContactGeometry headOn(double overlap, const Vec3& relativeVelocity) {
  ContactGeometry c;
  c.normal = Vec3(0, 0, 1);  // from i to j
  c.overlap = overlap;
  c.relativeVelocity = relativeVelocity;
  c.relativeAngularVelocity = Vec3::Zero();
  c.leverI = c.leverJ = 0.5e-3;
  c.reducedMass = 1e-6;
  c.reducedRadius = 0.25e-3;
  return c;
}
}  // namespace

TEST(ContactKernel, LinearNormalForceIsSpringPlusDashpot) {
  ContactState state;
  // i moves towards j at 0.2 m/s: the overlap grows at 0.2 m/s.
  const auto r = computeContact(benchLaw(), headOn(1e-5, Vec3(0, 0, 0.2)), state, 1e-6);
  const double expected = 2500 * 1e-5 + 5.73e-3 * 0.2;
  EXPECT_DOUBLE_EQ(r.normalForce, expected);
  EXPECT_DOUBLE_EQ(r.force.z(), -expected);  // pushes i away from j
  EXPECT_DOUBLE_EQ(r.force.x(), 0);
}

TEST(ContactKernel, RestitutionAndDurationScaleWithTheReducedMass) {
  PairLaw law;
  law.perReducedMass = true;
  law.normalStiffness = 1e8;  // kn / m*
  law.normalDamping = 50;     // gn / m*
  ContactState state;
  auto c = headOn(1e-6, Vec3(0, 0, 0.1));
  c.reducedMass = 2e-6;
  EXPECT_DOUBLE_EQ(computeContact(law, c, state, 1e-6).normalForce, 2e-6 * (1e8 * 1e-6 + 50 * 0.1));
  // The contact duration then is the same for every mass.
  EXPECT_DOUBLE_EQ(law.contactDuration(1e-6, 1), law.contactDuration(3e-3, 1));
}

TEST(ContactKernel, TangentialSpringStretchesWithSlidingVelocity) {
  ContactState state;
  const double dt = 1e-6;
  const auto r = computeContact(benchLaw(), headOn(1e-4, Vec3(0.01, 0, 0)), state, dt);
  EXPECT_DOUBLE_EQ(state.sliding.x(), 0.01 * dt);
  EXPECT_DOUBLE_EQ(r.force.x(), -714.3 * 0.01 * dt);  // opposes sliding, below the Coulomb limit
  // The friction force makes equal torques n x Ft * lever on both bodies (same sign: see the kernel's header).
  EXPECT_DOUBLE_EQ(r.torqueI.y(), 0.5e-3 * (-714.3 * 0.01 * dt));
  EXPECT_EQ(r.torqueI, r.torqueJ);
}

TEST(ContactKernel, CoulombLimitCapsTheTangentialForce) {
  ContactState state;
  state.sliding = Vec3(1e-3, 0, 0);  // far beyond the limit
  const auto r = computeContact(benchLaw(), headOn(1e-5, Vec3::Zero()), state, 1e-6);
  const double limit = 0.5 * 2500 * 1e-5;
  EXPECT_NEAR(std::hypot(r.force.x(), r.force.y()), limit, 1e-15);
  EXPECT_LT(r.force.x(), 0);
  // The spring is shortened to what the limit allows, so that unloading does not snap back.
  EXPECT_NEAR(state.sliding.x(), limit / 714.3, 1e-18);
}

TEST(ContactKernel, SpringIsRotatedIntoTheTangentPlane) {
  ContactState state;
  state.sliding = Vec3(1e-7, 0, 1e-7);  // has a normal component after the contact rotated
  computeContact(benchLaw(), headOn(1e-4, Vec3::Zero()), state, 1e-6);
  EXPECT_NEAR(state.sliding.z(), 0, 1e-20);
  EXPECT_NEAR(state.sliding.norm(), std::sqrt(2.0) * 1e-7, 1e-20);  // length kept
}

TEST(ContactKernel, FrictionlessLawHasNoTangentialForce) {
  PairLaw law = benchLaw();
  law.tangential = TangentialModel::None;
  ContactState state;
  const auto r = computeContact(law, headOn(1e-5, Vec3(1, 0, 0)), state, 1e-6);
  EXPECT_DOUBLE_EQ(r.force.x(), 0);
  EXPECT_EQ(r.torqueI, Vec3::Zero());
  EXPECT_EQ(state.sliding, Vec3::Zero());
}

TEST(ContactKernel, HertzElasticForceAndDamping) {
  PairLaw law;
  law.normal = NormalModel::Hertz;
  law.effectiveModulus = 1e9;
  law.tsujiAlpha = 0.5;
  ContactState state;
  auto c = headOn(1e-6, Vec3::Zero());
  const double elastic = 4.0 / 3.0 * 1e9 * std::sqrt(0.25e-3) * std::pow(1e-6, 1.5);
  EXPECT_NEAR(computeContact(law, c, state, 1e-6).normalForce, elastic, 1e-12 * elastic);
  c.relativeVelocity = Vec3(0, 0, 0.3);
  const double kn = 2 * 1e9 * std::sqrt(0.25e-3 * 1e-6);
  EXPECT_NEAR(computeContact(law, c, state, 1e-6).normalForce, elastic + 0.5 * std::sqrt(4.0 / 3.0 * 1e-6 * kn) * 0.3, 1e-9);
}

TEST(ContactKernel, HertzContactDurationFormula) {
  PairLaw law;
  law.normal = NormalModel::Hertz;
  law.effectiveModulus = 2e9;
  law.designSpeed = 3;
  EXPECT_DOUBLE_EQ(law.contactDuration(1e-3, 1e-3), 2.868 * std::pow(1e-6 / (1e-3 * 4e18 * 3), 0.2));
}

TEST(ContactKernel, MindlinStiffnessGrowsWithTheContactRadius) {
  PairLaw law = benchLaw();
  law.tangential = TangentialModel::Mindlin;
  law.effectiveShearModulus = 1e8;
  ContactState state;
  const double dt = 1e-6;
  const auto r = computeContact(law, headOn(1e-6, Vec3(1e-3, 0, 0)), state, dt);
  const double kt = 8 * 1e8 * std::sqrt(0.25e-3 * 1e-6);
  EXPECT_NEAR(r.force.x(), -kt * 1e-3 * dt, 1e-15);
}

TEST(ContactKernel, RollingResistanceOpposesRelativeRolling) {
  PairLaw law = benchLaw();
  law.rolling = RollingModel::SpringDashpotSlider;
  law.rollingStiffness = 100;
  law.rollingDamping = 1e-3;
  law.rollingFriction = 0.1;
  ContactState state;
  auto c = headOn(1e-5, Vec3::Zero());
  c.relativeAngularVelocity = Vec3(0, 2.0, 0);  // i rolls about y relative to j
  const auto r = computeContact(law, c, state, 1e-6);
  EXPECT_LT(r.torqueI.y(), 0);             // slows i's rolling
  EXPECT_DOUBLE_EQ(r.torqueJ.y(), -r.torqueI.y());
  // Saturated: the torque is mu_r R* |Fn|.
  state.rolling = Vec3(-1, 0, 0);
  const auto saturated = computeContact(law, c, state, 1e-6);
  EXPECT_NEAR(saturated.torqueI.norm(), 0.1 * 0.25e-3 * 2500 * 1e-5, 1e-15);
}

TEST(ContactKernel, ConstantTorqueRollingResistance) {
  PairLaw law = benchLaw();
  law.rolling = RollingModel::ConstantTorque;
  law.rollingFriction = 0.2;
  law.rollingRegularisation = 1e-4;
  ContactState state;
  auto c = headOn(1e-5, Vec3::Zero());
  c.relativeAngularVelocity = Vec3(0, -50.0, 0);  // rolling speed R* |w| = 12.5 mm/s, far above regularisation
  EXPECT_NEAR(computeContact(law, c, state, 1e-6).torqueI.y(), 0.2 * 0.25e-3 * 2500 * 1e-5, 1e-15);
}

TEST(ContactKernel, TorsionResistsRelativeSpin) {
  PairLaw law = benchLaw();
  law.torsion = TorsionModel::SpringDashpotSlider;
  law.torsionStiffness = 1e-4;
  law.torsionFriction = 0.1;
  ContactState state;
  auto c = headOn(1e-5, Vec3::Zero());
  c.relativeAngularVelocity = Vec3(0, 0, 10);  // spin about the normal
  const auto r = computeContact(law, c, state, 1e-6);
  EXPECT_DOUBLE_EQ(state.twist, 10 * 1e-6);
  EXPECT_DOUBLE_EQ(r.torqueI.z(), -1e-4 * 1e-5);
  EXPECT_DOUBLE_EQ(r.torqueJ.z(), 1e-4 * 1e-5);
}

TEST(ContactKernel, ReversibleAdhesionProfile) {
  PairLaw law = benchLaw();
  law.adhesion = AdhesionModel::LinearReversible;
  law.adhesionStiffness = 100;
  law.adhesionForce = 1e-4;
  EXPECT_DOUBLE_EQ(law.interactionDistance(), 1e-6);
  ContactState state;
  // Separated by half the reach: half the maximum attraction, pulling i towards j (+z).
  EXPECT_NEAR(computeContact(law, headOn(-0.5e-6, Vec3::Zero()), state, 1e-6).force.z(), 0.5e-4, 1e-18);
  // In contact: spring minus the full attraction.
  EXPECT_NEAR(computeContact(law, headOn(1e-5, Vec3::Zero()), state, 1e-6).normalForce, 2500 * 1e-5 - 1e-4, 1e-15);
  // Beyond the reach: nothing.
  EXPECT_EQ(computeContact(law, headOn(-2e-6, Vec3::Zero()), state, 1e-6).normalForce, 0);
}

TEST(PairLaw, ContactDurationOfTheBenchMaterial) {
  // BENCH.md: m = 1.309e-6 kg, reduced mass m/2, t_c = 5.10e-5 s.
  const double m = 2500 * 4.0 / 3.0 * std::numbers::pi * std::pow(0.5e-3, 3);
  EXPECT_NEAR(benchLaw().contactDuration(m / 2, 0.25e-3), 5.10e-5, 0.01e-5);
}
