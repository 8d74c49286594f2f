// Adhesion ('linear_reversible') and torsion ('spring_dashpot_slider' in the torsion slot) in the full engine:
// neighbour search within the adhesion reach, the pair loop, the wall loop and the integration, against
// statics and a harmonic oscillator.
//
// linear_reversible (the case reference): an attraction f_max in contact, f_max - k_a s at a separation s,
// zero beyond f_max / k_a. With the linear normal spring k d the static balance of a pair is k d = f_max, and
// of a sphere hanging under a ceiling k d = f_max - m g.
// Torsion: a torque -k_t theta about the normal, theta the relative twist. Two spheres spinning in opposite
// senses about their line of centres obey I1 w1' = -k_t theta, I2 w2' = k_t theta, so
// theta'' = -k_t (1/I1 + 1/I2) theta: the period is 2 pi sqrt(I*/k_t), I* = I1 I2 / (I1 + I2), I = (2/5) m R^2.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

#include "case_helpers.hpp"

using namespace dpm;

namespace {
constexpr double kKn = 1000, kFmax = 1e-3, kKa = 500;  // reach f_max / k_a = 2 um
constexpr double kR1 = 1e-3, kR2 = 2e-3;               // unequal: 2500 and 1000 kg/m^3

std::string pairCase(const std::string& torsion, double fmax, double gap, double spin1, double spin2) {
  char b[1600];
  std::snprintf(b, sizeof b,
                "simulation: {end_time: 1, time_step: 5e-6, domain: {min: [-0.01, -0.01, -0.01], max: [0.01, 0.01, 0.01]}}\n"
                "species: [{name: a, density: 2500}, {name: b, density: 1000}]\n"
                "contact_laws:\n  - normal: {type: linear_spring_dashpot, stiffness: %g, damping: 0.1}\n"
                "    adhesion: {type: linear_reversible, stiffness: %g, max_force: %g}\n%s"
                "particles:\n"
                "  - {type: particle, species: a, radius: %g, position: [%.17g, 0, 0], angular_velocity: [%.17g, 0, 0]}\n"
                "  - {type: particle, species: b, radius: %g, position: [%.17g, 0, 0], angular_velocity: [%.17g, 0, 0]}\n",
                kKn, kKa, fmax, torsion.c_str(), kR1, -kR1 - 0.5 * gap, spin1, kR2, kR2 + 0.5 * gap, spin2);
  return b;
}

double overlap(const Simulation& s) {
  const auto& p = s.particles();
  return p.radius[0] + p.radius[1] - (p.position[1] - p.position[0]).norm();
}
}  // namespace

// Released at rest 1 um apart (half the reach), the pair is pulled together by f_max - k_a s = 0.5 mN and
// settles, damped (gn = 0.1 kg/s: eta = gn / 2m* = 7.0e3 /s, so after 20 ms any motion is exp(-140) of what it
// was), at the overlap f_max / kn = 1 um. Only round-off remains: 1e-6 relative is generous.
TEST(ReferenceAdhesionTorsion, AdhesivePairIsPulledInAndSettlesAtTheEquilibriumOverlap) {
  const double gap = 0.5 * kFmax / kKa;
  RunPlan plan = test::planFromYaml("adhesion_pair", pairCase("", kFmax, gap, 0, 0));
  Simulation& s = *plan.simulation;
  s.ensureForces();
  const double attraction = kFmax - kKa * gap;
  EXPECT_NEAR(s.particles().force[0].x(), attraction, 1e-12 * kFmax) << "the pair must be found within the reach";
  EXPECT_NEAR(s.particles().force[1].x(), -attraction, 1e-12 * kFmax);
  while (s.time() < 20e-3) s.step();
  std::printf("[reference] adhesive pair: overlap %.6e m (expected %.6e, relative error %.2e)\n", overlap(s),
              kFmax / kKn, overlap(s) / (kFmax / kKn) - 1);
  EXPECT_NEAR(overlap(s) / (kFmax / kKn), 1, 1e-6);
  EXPECT_LT((s.particles().velocity[0] - s.particles().velocity[1]).norm(), 1e-9);
}

// A 1 mm sphere (2500 kg/m^3) under a ceiling (plane z = 0 facing down) with gravity: it hangs at
// k d = f_max - m g. The same damping argument (eta = gn / 2m = 4.8e3 /s over 20 ms).
TEST(ReferenceAdhesionTorsion, SphereHangsUnderAnAdhesiveCeilingAtTheStaticBalance) {
  char b[1200];
  std::snprintf(b, sizeof b,
                "simulation: {end_time: 1, time_step: 5e-6, gravity: [0, 0, -9.81], domain: {min: [-0.01, -0.01, -0.01], max: [0.01, 0.01, 0.01]}}\n"
                "species: [{name: a, density: 2500}]\n"
                "contact_laws:\n  - normal: {type: linear_spring_dashpot, stiffness: %g, damping: 0.1}\n"
                "    adhesion: {type: linear_reversible, stiffness: %g, max_force: %g}\n"
                "particles: [{type: particle, species: a, radius: %g, position: [0, 0, %.17g]}]\n"
                "walls: [{type: plane, species: a, point: [0, 0, 0], normal: [0, 0, -1]}]\n",
                kKn, kKa, kFmax, kR1, -kR1);
  RunPlan plan = test::planFromYaml("adhesion_ceiling", b);
  Simulation& s = *plan.simulation;
  while (s.time() < 20e-3) s.step();
  const double mg = s.particles().mass(0) * 9.81, expected = (kFmax - mg) / kKn;
  const double measured = s.particles().position[0].z() + kR1;  // the sphere's top above the ceiling
  std::printf("[reference] hanging sphere: overlap %.6e m (expected %.6e, relative error %.2e)\n", measured, expected,
              measured / expected - 1);
  EXPECT_NEAR(measured / expected, 1, 1e-6);
  EXPECT_NEAR(s.walls()[0]->force.z(), -mg, 1e-6 * mg) << "the ceiling carries the weight (pulled down)";
}

// The pair held at its adhesive equilibrium, spun in opposite senses about the line of centres with zero total
// angular momentum (w2 = -w1 I1/I2). k_t = 1e-5 N m/rad gives w_t = sqrt(k_t / I*) = 1.6e3 rad/s (T = 3.9 ms,
// 790 steps). The peak torque sqrt(k_t I*) |w1 - w2| = 6e-8 N m stays below the torsion slider's limit
// mu_o R* f_max = 3.3e-7 N m (mu_o = 1), so the spring never slips. Velocity Verlet's frequency error is
// (w_t dt)^2 / 24 = 3e-6; the zero crossings of the relative spin are interpolated where its curvature
// vanishes. 1e-4 is 30 times these bounds.
TEST(ReferenceAdhesionTorsion, TorsionSpringOscillatesWithThePeriodOfTheReducedMomentOfInertia) {
  const double m1 = 2500 * 4.0 / 3.0 * std::numbers::pi * std::pow(kR1, 3);
  const double m2 = 1000 * 4.0 / 3.0 * std::numbers::pi * std::pow(kR2, 3);
  const double i1 = 0.4 * m1 * kR1 * kR1, i2 = 0.4 * m2 * kR2 * kR2, iStar = i1 * i2 / (i1 + i2), kt = 1e-5;
  const double period = 2 * std::numbers::pi * std::sqrt(iStar / kt);
  const double w1 = 9.0, w2 = -w1 * i1 / i2;
  const double fmax = 0.5 * kFmax;  // an equilibrium overlap of 0.5 um: below the load-time overlap check's 1 um
  RunPlan plan = test::planFromYaml(
      "torsion_pair",
      pairCase("    torsion: {type: spring_dashpot_slider, stiffness: 1e-5, friction: 1}\n", fmax, -fmax / kKn, w1, w2));
  Simulation& s = *plan.simulation;
  const auto& p = s.particles();
  auto relativeSpin = [&] { return p.angularVelocity[0].x() - p.angularVelocity[1].x(); };
  std::vector<double> downCrossings;  // the relative spin starts positive and falls through zero
  double previous = relativeSpin(), previousTime = 0, largest = 0;
  while (s.time() < 3.2 * period) {
    s.step();
    const double now = relativeSpin();
    if (previous > 0 && now <= 0) downCrossings.push_back(previousTime + (s.time() - previousTime) * previous / (previous - now));
    largest = std::max(largest, std::abs(now));
    previous = now, previousTime = s.time();
  }
  ASSERT_EQ(downCrossings.size(), 3u);
  const double measured = (downCrossings[2] - downCrossings[0]) / 2;
  std::printf("[reference] torsion period: %.6e s (expected %.6e, relative error %.2e)\n", measured, period,
              measured / period - 1);
  EXPECT_NEAR(measured / period, 1, 1e-4);
  // theta = 0 at t = 0, so the first crossing is at a quarter period, give or take one step: the forces of
  // t = 0 already add w(0) dt to the twist of a contact present from the start (the spring leads by one step).
  EXPECT_NEAR(downCrossings[0], 0.25 * period, 5e-6 + 1e-4 * period);
  EXPECT_NEAR(largest / (w1 - w2), 1, 1e-4);  // undamped, below the slider's limit: no loss
  EXPECT_NEAR(overlap(s) / (fmax / kKn), 1, 1e-6) << "the twist must not disturb the normal contact";
}

// The same pair with a torsion dashpot g: theta'' + (g/I*) theta' + (k_t/I*) theta = 0, an underdamped
// oscillator whose relative spin peaks decay by exp(-g T_d / 2I*) per damped period T_d = 2 pi / w_d,
// w_d = sqrt(k_t/I* - (g/2I*)^2). g = 6.2e-10 N m s/rad gives a damping ratio of 0.05 (a decay of 27% a period).
// The peaks are sampled every step: (w dt)^2 / 8 = 8e-6 relative; 1e-3 allows for the interpolation.
TEST(ReferenceAdhesionTorsion, TorsionDashpotDampsTheTwistAtTheAnalyticRate) {
  const double m1 = 2500 * 4.0 / 3.0 * std::numbers::pi * std::pow(kR1, 3);
  const double m2 = 1000 * 4.0 / 3.0 * std::numbers::pi * std::pow(kR2, 3);
  const double i1 = 0.4 * m1 * kR1 * kR1, i2 = 0.4 * m2 * kR2 * kR2, iStar = i1 * i2 / (i1 + i2), kt = 1e-5, g = 6.2e-10;
  const double gamma = g / (2 * iStar), wd = std::sqrt(kt / iStar - gamma * gamma);
  const double w1 = 9.0, w2 = -w1 * i1 / i2, fmax = 0.5 * kFmax;
  RunPlan plan = test::planFromYaml(
      "torsion_damped", pairCase("    torsion: {type: spring_dashpot_slider, stiffness: 1e-5, damping: 6.2e-10, friction: 1}\n",
                                 fmax, -fmax / kKn, w1, w2));
  Simulation& s = *plan.simulation;
  const auto& p = s.particles();
  auto relativeSpin = [&] { return p.angularVelocity[0].x() - p.angularVelocity[1].x(); };
  // Positive peaks of the relative spin: a parabola through the three samples around each local maximum.
  std::vector<double> peaks;
  double before = relativeSpin(), now = before;
  s.step();
  now = relativeSpin();
  while (s.time() < 2.6 * 2 * std::numbers::pi / wd) {
    s.step();
    const double next = relativeSpin();
    if (now > before && now >= next && now > 0)
      peaks.push_back(now + 0.125 * (next - before) * (next - before) / (2 * now - before - next));
    before = now, now = next;
  }
  ASSERT_GE(peaks.size(), 2u);
  const double ratio = peaks[1] / peaks[0], expected = std::exp(-gamma * 2 * std::numbers::pi / wd);
  std::printf("[reference] torsion damping: peak ratio %.6f (expected %.6f)\n", ratio, expected);
  EXPECT_NEAR(ratio / expected, 1, 1e-3);
}

// The torsion period with a single species (equal spheres, I* = I/2): the twist history must be kept for a
// scene whose one law has a torsion spring (the pair list keeps spin history only when some law needs it).
TEST(ReferenceAdhesionTorsion, TorsionSpringOfASingleSpeciesKeepsItsTwist) {
  const double m = 2500 * 4.0 / 3.0 * std::numbers::pi * std::pow(kR1, 3), i = 0.4 * m * kR1 * kR1, kt = 1e-5;
  const double period = 2 * std::numbers::pi * std::sqrt(0.5 * i / kt);
  char text[1600];
  std::snprintf(text, sizeof text,
                "simulation: {end_time: 1, time_step: 5e-6, domain: {min: [-0.01, -0.01, -0.01], max: [0.01, 0.01, 0.01]}}\n"
                "species: [{name: a, density: 2500}]\n"
                "contact_laws:\n  - normal: {type: linear_spring_dashpot, stiffness: %g, damping: 0.1}\n"
                "    adhesion: {type: linear_reversible, stiffness: %g, max_force: %g}\n"
                "    torsion: {type: spring_dashpot_slider, stiffness: 1e-5, friction: 1}\n"
                "particles:\n"
                "  - {type: particle, species: a, radius: %g, position: [%.17g, 0, 0], angular_velocity: [5, 0, 0]}\n"
                "  - {type: particle, species: a, radius: %g, position: [%.17g, 0, 0], angular_velocity: [-5, 0, 0]}\n",
                kKn, kKa, 0.5 * kFmax, kR1, -kR1 + 0.25 * kFmax / kKn, kR1, kR1 - 0.25 * kFmax / kKn);
  RunPlan plan = test::planFromYaml("torsion_one_species", text);
  Simulation& s = *plan.simulation;
  const auto& p = s.particles();
  // Half a period later the relative spin has turned round: -10 rad/s, to the (w dt)^2 accuracy of the scheme.
  while (s.time() < 0.5 * period) s.step();
  const double relative = p.angularVelocity[0].x() - p.angularVelocity[1].x();
  std::printf("[reference] single-species torsion: relative spin %.6f rad/s after half a period (expected -10)\n", relative);
  EXPECT_NEAR(relative, -10, 0.01);
}
