// Independent references for head-on collisions of UNEQUAL spheres (radii 1 mm and 10 mm, different species and
// densities, a mass ratio of 1:128) and of a sphere against a wall (infinite mass: m* = m, R* = R). Every
// closed form uses the reduced mass m* = m1 m2 / (m1 + m2) and the reduced radius R* = R1 R2 / (R1 + R2),
// which the engine must get right for every pair, not only for equal ones.
//
// Hertz (Johnson, "Contact Mechanics", 1985, sec. 11.4; the elastic case of Thornton's and of Chung & Ooi's
// benchmarks, Granular Matter 13, 2011): with F = (4/3) E* sqrt(R*) d^(3/2) and impact speed v,
//   d_max = (15 m* v^2 / (16 E* sqrt(R*)))^(2/5),   F_max = (4/3) E* sqrt(R*) d_max^(3/2),
//   t_c = 2 (d_max / v) int_0^1 (1 - x^(5/2))^(-1/2) dx = (d_max / v) (4/5) sqrt(pi) Gamma(2/5) / Gamma(9/10)
//       = 2.943 d_max / v  (= 2.868 (m*^2 / (R* E*^2 v))^(1/5)),
// with 1/E* = (1 - nu1^2)/E1 + (1 - nu2^2)/E2.
// Linear spring-dashpot (the damped oscillator of the overlap, e.g. Schafer, Dippel & Wolf, J. Phys. I France
// 6, 1996): m* d'' + g d' + k d = 0, eta = g / (2 m*), w = sqrt(k/m* - eta^2),
//   d(t) = (v/w) exp(-eta t) sin(w t),  t_c = pi / w,  e = exp(-eta t_c).
// Momentum: m1 v1 + m2 v2 is conserved, and the restitution applies to the relative velocity, so
//   v1' = (m1 v1 + m2 v2 - m2 e (v1 - v2)) / (m1 + m2),  v2' = (m1 v1 + m2 v2 + m1 e (v1 - v2)) / (m1 + m2).
//
// Tolerances: velocity Verlet errs by O((dt/t_c)^2) in the phase and energy of a smooth contact (about 1e-4 at
// dt = t_c/200); sampling the peak of d(t) at steps misses it by (5/32) (2.94 dt/t_c)^2 (Hertz) relative; the
// contact's ends are found by linear interpolation of the gap between steps. A linear dashpot force jumps to
// g v at the first touch: sampled at step ends, the impulse errs by at most g v dt/2 at each end, so e by
// (1 + e) eta dt. Each tolerance is a few times its bound and far below what a wrong m* or R* does
// (a factor 0.25 (R1 + R2) for R* is 3x too large for 1 mm - 10 mm; an arithmetic-mean mass is 64x too large).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "case_helpers.hpp"

using namespace dpm;

namespace {
constexpr double kPi = std::numbers::pi;
constexpr double kR1 = 1e-3, kR2 = 10e-3, kRho1 = 7800, kRho2 = 1000;
constexpr double kE1 = 1e8, kNu1 = 0.3, kE2 = 2e8, kNu2 = 0.45;
const double kM1 = kRho1 * 4.0 / 3.0 * kPi * std::pow(kR1, 3), kM2 = kRho2 * 4.0 / 3.0 * kPi * std::pow(kR2, 3);
const double kMassStar = kM1 * kM2 / (kM1 + kM2);
constexpr double kRadiusStar = kR1 * kR2 / (kR1 + kR2);

// The two species, and either the pair (a small sphere moving at +v1 towards a large one at -v2 along x, a
// micrometre apart) or the small sphere moving down at v onto a rigid plane z = 0.
std::string pairCase(const std::string& law, double dt, double v1, double v2) {
  char b[1500];
  std::snprintf(b, sizeof b,
                "simulation: {end_time: 1, time_step: %.17g, domain: {min: [-0.03, -0.03, -0.03], max: [0.03, 0.03, 0.03]}}\n"
                "species:\n  - {name: small, density: %g, youngs_modulus: %g, poisson_ratio: %g}\n"
                "  - {name: large, density: %g, youngs_modulus: %g, poisson_ratio: %g}\n"
                "contact_laws: [{normal: %s}]\n"
                "particles:\n  - {type: particle, species: small, radius: %g, position: [%.17g, 0, 0], velocity: [%g, 0, 0]}\n"
                "  - {type: particle, species: large, radius: %g, position: [%.17g, 0, 0], velocity: [%g, 0, 0]}\n",
                dt, kRho1, kE1, kNu1, kRho2, kE2, kNu2, law.c_str(), kR1, -kR1 - 1e-6, v1, kR2, kR2, -v2);
  return b;
}
std::string wallCase(const std::string& law, double dt, double v) {
  char b[1500];
  std::snprintf(b, sizeof b,
                "simulation: {end_time: 1, time_step: %.17g, domain: {min: [-0.01, -0.01, -0.01], max: [0.01, 0.01, 0.01]}}\n"
                "species:\n  - {name: small, density: %g, youngs_modulus: %g, poisson_ratio: %g}\n"
                "  - {name: floor, density: 1000, rigid: true}\n"
                "contact_laws: [{normal: %s}]\n"
                "particles:\n  - {type: particle, species: small, radius: %g, position: [0, 0, %.17g], velocity: [0, 0, %g]}\n"
                "walls: [{type: plane, species: floor, point: [0, 0, 0], normal: [0, 0, 1]}]\n",
                dt, kRho1, kE1, kNu1, law.c_str(), kR1, kR1 + 1e-6, -v);
  return b;
}

struct Collision {
  double duration = 0, peakOverlap = 0, peakForce = 0;
  Vec3 v1 = Vec3::Zero(), v2 = Vec3::Zero();  // after
};

// Steps through one collision. The gap (surface separation) is measured from the positions: against the wall
// (`wall`) it is z - R1, else the centre distance minus R1 + R2.
Collision collide(Simulation& s, bool wall) {
  const auto& p = s.particles();
  auto gap = [&] {
    return wall ? p.position[0].z() - kR1 : (p.position[1] - p.position[0]).norm() - kR1 - (p.radius[1]);
  };
  Collision c;
  double start = -1, previous = gap(), previousTime = 0;
  for (long n = 0; n < 1000000; ++n) {
    s.step();
    const double g = gap();
    if (start < 0 && g < 0) start = previousTime + (s.time() - previousTime) * previous / (previous - g);
    if (start >= 0 && g >= 0) {  // separated
      c.duration = previousTime + (s.time() - previousTime) * previous / (previous - g) - start;
      break;
    }
    if (g < 0) c.peakOverlap = std::max(c.peakOverlap, -g), c.peakForce = std::max(c.peakForce, p.force[0].norm());
    previous = g, previousTime = s.time();
  }
  for (int k = 0; k < 5; ++k) s.step();  // clear of the contact
  c.v1 = p.velocity[0];
  if (!wall) c.v2 = p.velocity[1];
  return c;
}

struct Hertz {
  double overlap, force, duration;
};
Hertz hertz(double massStar, double radiusStar, double modulusStar, double v) {
  const double overlap = std::pow(15 * massStar * v * v / (16 * modulusStar * std::sqrt(radiusStar)), 0.4);
  const double integral = 0.4 * std::sqrt(kPi) * std::tgamma(0.4) / std::tgamma(0.9);  // 1.4717
  return {overlap, 4.0 / 3.0 * modulusStar * std::sqrt(radiusStar) * std::pow(overlap, 1.5), 2 * integral * overlap / v};
}

void report(const char* name, double measured, double expected) {
  std::printf("[reference] %s: %.6g (expected %.6g, relative error %.2e)\n", name, measured, expected,
              measured / expected - 1);
}
// Duration, peak overlap and peak force against Johnson's closed forms, at dt = t_c/200 (F ~ d^(3/2): its
// tolerance is 3/2 of the overlap's).
void expectHertz(const std::string& label, const Collision& c, const Hertz& h) {
  report((label + " t_c").c_str(), c.duration, h.duration);
  report((label + " d_max").c_str(), c.peakOverlap, h.overlap);
  report((label + " F_max").c_str(), c.peakForce, h.force);
  EXPECT_NEAR(c.duration / h.duration, 1, 2e-3) << label;
  EXPECT_NEAR(c.peakOverlap / h.overlap, 1, 1e-3) << label;
  EXPECT_NEAR(c.peakForce / h.force, 1, 1.5e-3) << label;
}
}  // namespace

TEST(ReferenceCollisions, HertzUnequalSpheresMatchJohnsonsClosedForms) {
  const double v1 = 0.8, v2 = 0.2, v = v1 + v2;  // impact speed 1 m/s
  const double modulusStar = 1 / ((1 - kNu1 * kNu1) / kE1 + (1 - kNu2 * kNu2) / kE2);
  const Hertz h = hertz(kMassStar, kRadiusStar, modulusStar, v);
  const double dt = h.duration / 200;
  RunPlan plan = test::planFromYaml("hertz_unequal", pairCase("{type: hertz, restitution: 1}", dt, v1, v2));
  const Collision c = collide(*plan.simulation, false);
  expectHertz("hertz pair", c, h);  // F ~ d^(3/2)
  // Elastic (e = 1): the small sphere's velocity after, from momentum and restitution on the relative velocity.
  const double p = kM1 * v1 - kM2 * v2, after1 = (p - kM2 * v) / (kM1 + kM2);
  report("hertz pair v1'", c.v1.x(), after1);
  EXPECT_NEAR(c.v1.x() / after1, 1, 1e-3);
  EXPECT_NEAR((kM1 * c.v1 + kM2 * c.v2).x(), p, 1e-12 * kM2 * v2);  // every force has its reaction
}

TEST(ReferenceCollisions, HertzSphereAgainstARigidWallHasTheInfiniteMassLimit) {
  const double v = 1, modulusStar = kE1 / (1 - kNu1 * kNu1);  // the rigid floor drops out of E*
  const double mass = kM1;
  const Hertz h = hertz(mass, kR1, modulusStar, v);  // m* = m, R* = R
  RunPlan plan = test::planFromYaml("hertz_wall", wallCase("{type: hertz, restitution: 1}", h.duration / 200, v));
  const Collision c = collide(*plan.simulation, true);
  expectHertz("hertz wall", c, h);
  EXPECT_NEAR(c.v1.z() / v, 1, 1e-3);  // rebounds at the impact speed
}

// Given kn and gn, the engine needs no reduced mass: the dynamics of the two masses must still produce the
// oscillator of m*. The peak force max(k d + g d') is taken from the closed form d(t) on a fine grid.
TEST(ReferenceCollisions, LinearSpringDashpotUnequalSpheresMatchTheDampedOscillator) {
  const double k = 1000, g = 0.025, v1 = 0.08, v2 = 0.02, v = v1 + v2;
  const double eta = g / (2 * kMassStar), w = std::sqrt(k / kMassStar - eta * eta), tc = kPi / w;
  const double e = std::exp(-eta * tc);
  double peakOverlap = 0, peakForce = 0;
  for (int n = 0; n <= 100000; ++n) {
    const double t = tc * n / 100000, d = v / w * std::exp(-eta * t) * std::sin(w * t);
    const double rate = v * std::exp(-eta * t) * (std::cos(w * t) - eta / w * std::sin(w * t));
    peakOverlap = std::max(peakOverlap, d), peakForce = std::max(peakForce, k * d + g * rate);
  }
  const double dt = tc / 400;
  RunPlan plan = test::planFromYaml(
      "linear_unequal", pairCase("{type: linear_spring_dashpot, stiffness: 1000, damping: 0.025}", dt, v1, v2));
  const Collision c = collide(*plan.simulation, false);
  const double measuredE = (c.v2 - c.v1).x() / v;
  report("linear pair t_c", c.duration, tc);
  report("linear pair e", measuredE, e);
  report("linear pair d_max", c.peakOverlap, peakOverlap);
  report("linear pair F_max", c.peakForce, peakForce);
  EXPECT_NEAR(e, 0.8, 0.02);  // the material meant: a strongly damped contact
  EXPECT_NEAR(c.duration / tc, 1, dt / tc);            // the force jumps at both ends: one step
  EXPECT_NEAR(measuredE, e, 2 * (1 + e) * eta * dt);   // twice the dashpot's sampling bound
  EXPECT_NEAR(c.peakOverlap / peakOverlap, 1, 2 * eta * dt + 1e-4);
  // The peak (k d_max = 8 g v here, so not the dashpot's jump at first touch) inherits the onset's impulse error.
  EXPECT_NEAR(c.peakForce / peakForce, 1, 2 * (1 + e) * eta * dt);
  const double p = kM1 * v1 - kM2 * v2;
  EXPECT_NEAR(c.v1.x(), (p - kM2 * e * v) / (kM1 + kM2), 2 * (1 + e) * eta * dt * v);
  EXPECT_NEAR((kM1 * c.v1 + kM2 * c.v2).x(), p, 1e-12 * kM2 * v2);
}

// Given as restitution and contact duration, the law scales kn and gn by each pair's reduced mass, so e and t_c
// hold for every pair of masses: the unequal pair and the sphere on a wall (m* = m) both have e = 0.7 and
// t_c = 0.2 ms.
TEST(ReferenceCollisions, LinearRestitutionAndDurationHoldForUnequalMassesAndForAWall) {
  const double e = 0.7, tc = 2e-4, dt = tc / 400, eta = -std::log(e) / tc;
  const std::string law = "{type: linear_spring_dashpot, restitution: 0.7, contact_duration: 2e-4}";
  RunPlan pair = test::planFromYaml("restitution_unequal", pairCase(law, dt, 0.8, 0.2));
  const Collision c = collide(*pair.simulation, false);
  const double measuredE = (c.v2 - c.v1).x() / 1.0;
  report("restitution pair t_c", c.duration, tc);
  report("restitution pair e", measuredE, e);
  EXPECT_NEAR(c.duration / tc, 1, dt / tc);
  EXPECT_NEAR(measuredE, e, 2 * (1 + e) * eta * dt);
  const double p = kM1 * 0.8 - kM2 * 0.2;
  EXPECT_NEAR(c.v1.x(), (p - kM2 * e * 1.0) / (kM1 + kM2), 2 * (1 + e) * eta * dt);
  RunPlan wall = test::planFromYaml("restitution_wall", wallCase(law, dt, 1.0));
  const Collision w = collide(*wall.simulation, true);
  report("restitution wall t_c", w.duration, tc);
  report("restitution wall e", w.v1.z(), e);
  EXPECT_NEAR(w.duration / tc, 1, dt / tc);
  EXPECT_NEAR(w.v1.z(), e, 2 * (1 + e) * eta * dt);
}

// clamp_tensile: the normal force max(0, k d + g d'). Without the clamp a damped contact pulls at its end; with it
// the contact ends where k d + g d' = 0, while the overlap is still positive: from the oscillator d(t) above,
//   tan(w t*) = -2 eta w / (w^2 - eta^2),  w t* = pi - atan(2 eta w / (w^2 - eta^2)),
//   e* = -d'(t*)/v = exp(-eta t*) (-cos(w t*) + (eta/w) sin(w t*))
// (Schwager & Poeschel, "Coefficient of restitution and linear-dashpot model revisited", Granular Matter 9,
// 2007). Here e = 0.5 unclamped and e* = 0.550: far apart against the sampling bound 2 (1 + e) eta dt = 0.006.
TEST(ReferenceCollisions, ClampedLinearDashpotNeverPullsAndEndsWhereTheForceVanishes) {
  const double k = 1000, mass = kM1;  // the sphere against the rigid plane: m* = m
  const double eta = std::log(2.0) * std::sqrt(k / mass) / std::sqrt(kPi * kPi + std::log(2.0) * std::log(2.0));
  const double w = std::sqrt(k / mass - eta * eta), g = 2 * eta * mass, tc = kPi / w;
  const double unclamped = std::exp(-eta * tc);
  const double wt = kPi - std::atan(2 * eta * w / (w * w - eta * eta)), tStar = wt / w;
  const double clamped = std::exp(-eta * tStar) * (-std::cos(wt) + eta / w * std::sin(wt));
  const double dt = tc / 400, v = 0.1;
  for (const bool clamp : {false, true}) {
    char text[200];
    std::snprintf(text, sizeof text, "{type: linear_spring_dashpot, stiffness: %.17g, damping: %.17g, clamp_tensile: %s}",
                  k, g, clamp ? "true" : "false");
    RunPlan plan = test::planFromYaml("clamp", wallCase(text, dt, v));
    Simulation& s = *plan.simulation;
    double leastForce = 0, forceEnd = -1;
    const auto& p = s.particles();
    for (long n = 0; n < 4000 && !(p.velocity[0].z() > 0 && p.position[0].z() > kR1); ++n) {
      s.step();
      if (p.position[0].z() < kR1) {
        leastForce = std::min(leastForce, p.force[0].z());
        if (forceEnd < 0 && p.velocity[0].z() > 0 && p.force[0].z() <= 0) forceEnd = s.time();
      }
    }
    const double e = p.velocity[0].z() / v, expected = clamp ? clamped : unclamped;
    report(clamp ? "clamped e" : "unclamped e", e, expected);
    EXPECT_NEAR(e, expected, 2 * (1 + expected) * eta * dt) << (clamp ? "clamped" : "unclamped");
    if (clamp) {
      EXPECT_EQ(leastForce, 0) << "a clamped contact must never pull";
    } else {
      EXPECT_LT(leastForce, -0.01 * k * v / w) << "the plain dashpot pulls at the end of the contact";
    }
  }
  EXPECT_NEAR(unclamped, 0.5, 1e-12);
  EXPECT_GT(clamped - unclamped, 0.04);
}
