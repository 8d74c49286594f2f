// Independent references for friction against a moving wall: a sphere dropped on a conveyor plane and on the
// bottom of a rotating drum.
//
// Reference: the classic billiard-ball result (Coriolis 1835, "Theorie mathematique des effets du jeu de
// billard"; Routh, "Elementary Rigid Dynamics", the sphere on a rough plane). A solid sphere (I = 2/5 m R^2)
// whose contact point slips at u relative to the surface feels the Coulomb force mu N against the slip; the
// force accelerates the centre by mu g and spins the sphere by R mu m g / I, so the slip decays at
//   du/dt = mu g (1 + m R^2 / I) = (7/2) mu g.
// Starting at rest on a surface moving at V, the slip vanishes at t* = 2V / (7 mu g), when the centre moves at
// mu g t* = 2V/7; from then on the sphere rolls without slipping (no force: the centre speed stays 2V/7).
//
// What the spring-based model adds (the tolerances below):
// - the tangential spring must stretch to mu N / kt before the force reaches mu N: an elastic stage of
//   t_e = mu N / (kt V), which delays t* by at most t_e / 2;
// - the engine's lever arm is R - overlap/2, which changes the factor 7/2 to 1 + (5/2)(1 - overlap/2R)^2,
//   a relative change of (5/7)(overlap/R);
// - the slip changes sign within one step: dt;
// - after t* the loaded spring (mu N / kt) oscillates with the tangential mode omega_t = sqrt((7/2) kt / m)
//   (the contact point's effective mass is 2m/7): the slip swings by +-(7/2) mu g / omega_t and the centre
//   speed by +-mu g / omega_t, whose mean over a window W is within 2 mu g / (omega_t^2 W) of 2V/7.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "case_helpers.hpp"

using namespace dpm;

namespace {
constexpr double kR = 1e-3, kDensity = 2500, kG = 9.81, kMu = 0.5, kKn = 1000, kKt = 285.7, kV = 0.1;
constexpr double kDt = 5e-6;  // t_c / 64 of the normal contact (t_c = pi sqrt(m / kn) = 3.2e-4 s)
const double kMass = kDensity * 4.0 / 3.0 * M_PI * kR * kR * kR;
const double kOverlap = kMass * kG / kKn;  // the sphere starts at its equilibrium overlap: N = m g from t = 0

std::string law() {
  return "contact_laws:\n  - normal: {type: linear_spring_dashpot, stiffness: " + std::to_string(kKn) +
         ", damping: 0.02}\n    tangential: {type: linear_coulomb, stiffness: " + std::to_string(kKt) +
         ", friction: " + std::to_string(kMu) + "}\n";
}

std::string sphereAt(double z) {
  char buffer[200];
  std::snprintf(buffer, sizeof buffer, "particles:\n  - {type: particle, species: g, radius: %.17g, position: [0, 0, %.17g]}\n",
                kR, z);
  return buffer;
}

// The bounds the header derives, for a surface speed V and normal force m g.
struct Expected {
  double tStar = 2 * kV / (7 * kMu * kG);
  double elasticDelay = kMu * kMass * kG / (2 * kKt * kV);
  double lever = 5.0 / 7.0 * kOverlap / kR;  // relative
  double omegaT = std::sqrt(3.5 * kKt / kMass);
};

// Slip of the sphere's contact point relative to the wall's material point there, along the wall's motion.
double slip(const Simulation& s, const Vec3& outward) {
  const auto& p = s.particles();
  const Vec3 contact = p.position[0] + kR * outward;
  const Vec3 wallVelocity = s.walls()[0]->velocityAt(contact);
  const Vec3 sphereVelocity = p.velocity[0] + p.angularVelocity[0].cross(kR * outward);
  return (sphereVelocity - wallVelocity).dot(wallVelocity.normalized());
}

struct Watched {
  double tStar = -1;         // first zero of the slip, interpolated between steps
  double slopeEarly = 0;     // du/dt between 0.2 t* and 0.8 t* (predicted)
  double largestSlipAfter = 0;
  double meanSpeedAfter = 0;  // centre speed along the wall's motion, over [t* + 1 ms, end]
};

// Steps a single-sphere scene to `end`, watching the slip; `outward(x)` is the unit vector from the centre
// towards the contact point.
template <class Outward>
Watched watch(Simulation& s, double end, const Expected& e, Outward outward) {
  Watched r;
  double previousSlip = slip(s, outward(s.particles().position[0])), previousTime = 0;
  double uA = 0, uB = 0;
  Vec3 xStart = Vec3::Zero();
  double tStart = -1;
  const Vec3 direction = s.walls()[0]->velocityAt(s.particles().position[0] + kR * outward(s.particles().position[0])).normalized();
  while (s.time() < end) {
    s.step();
    const double t = s.time(), u = slip(s, outward(s.particles().position[0]));
    if (r.tStar < 0 && u >= 0) r.tStar = previousTime + (t - previousTime) * (-previousSlip) / (u - previousSlip);
    if (uA == 0 && t >= 0.2 * e.tStar) uA = u;
    if (uB == 0 && t >= 0.8 * e.tStar) uB = u, r.slopeEarly = (uB - uA) / (0.6 * e.tStar);
    if (r.tStar > 0 && t > r.tStar + 1e-3) {
      if (tStart < 0) tStart = t, xStart = s.particles().position[0];
      r.largestSlipAfter = std::max(r.largestSlipAfter, std::abs(u));
    }
    previousSlip = u, previousTime = t;
  }
  r.meanSpeedAfter = (s.particles().position[0] - xStart).dot(direction) / (s.time() - tStart);
  return r;
}
}  // namespace

TEST(ReferenceMovingWalls, SphereOnAConveyorReachesRollingAtTwoSeventhsOfTheBeltSpeed) {
  const std::string text = "simulation: {end_time: 1, time_step: " + std::to_string(kDt) +
                           ", gravity: [0, 0, -9.81], domain: {min: [-0.05, -0.01, -0.01], max: [0.05, 0.01, 0.01]}}\n"
                           "species: [{name: g, density: 2500}]\n" + law() + sphereAt(kR - kOverlap) +
                           "walls:\n  - {type: plane, species: g, point: [0, 0, 0], normal: [0, 0, 1], velocity: [0.1, 0, 0]}\n";
  RunPlan plan = test::planFromYaml("conveyor", text);
  const Expected e;
  const double window = 4e-3;
  const Watched r = watch(*plan.simulation, e.tStar + 1e-3 + window, e, [](const Vec3&) { return Vec3(0, 0, -1); });
  ASSERT_GT(r.tStar, 0) << "the slip never vanished: the belt does not drag the sphere";
  std::printf("[reference] conveyor: slope %.3e, t* %.3e, speed %.3e, slip after %.3e (relative errors)\n",
              r.slopeEarly / (3.5 * kMu * kG) - 1, r.tStar / e.tStar - 1, r.meanSpeedAfter / (2.0 / 7.0 * kV) - 1,
              r.largestSlipAfter / kV);
  // Slip decay rate (7/2) mu g while sliding: only the lever arm's (5/7) overlap/R = 7e-5 differs.
  EXPECT_NEAR(r.slopeEarly / (3.5 * kMu * kG), 1.0, 2 * e.lever) << r.slopeEarly;
  // t* = 2V/(7 mu g) = 5.83 ms, within the elastic delay (0.9 us) + the lever (0.4 us) + one step (5 us): 1.1e-3.
  EXPECT_NEAR(r.tStar, e.tStar, e.elasticDelay + e.lever * e.tStar + kDt) << "t* = " << e.tStar;
  // Rolling at 2V/7: the error of t* carries over, and the tangential mode's swing averages out over the window.
  const double speedTolerance = 2.0 / 7.0 * kV * (e.elasticDelay + e.lever * e.tStar + kDt) / e.tStar +
                                2 * kMu * kG / (e.omegaT * e.omegaT * window);
  EXPECT_NEAR(r.meanSpeedAfter, 2.0 / 7.0 * kV, speedTolerance);
  // Rolling without slip: what slip remains is the tangential spring's oscillation, (7/2) mu g / omega_t = 1.8% of V.
  EXPECT_LT(r.largestSlipAfter, 1.1 * 3.5 * kMu * kG / e.omegaT);
}

// A sphere at the bottom of a drum of radius Rd = 0.1 m turning at Omega = 1 rad/s (surface speed 0.1 m/s).
// The flat-conveyor result holds to first order in the curvature: while slipping the sphere moves
// 2V^2/(49 mu g) = 83 um, i.e. theta < 8.5e-4 rad round the drum, so gravity's tangential component g sin(theta)
// changes the slip rate by < theta/(3.5 mu) = 4.9e-4, and the centripetal load m v^2/(Rd - R) raises N by
// < (2V/7)^2 / (g (Rd - R)) = 8.4e-4 (the two act in opposite directions; their sum bounds the error of t*).
TEST(ReferenceMovingWalls, SphereInARotatingDrumIsDraggedToTheSurfaceSpeed) {
  const double drum = 0.1;
  const std::string text =
      "simulation: {end_time: 1, time_step: " + std::to_string(kDt) +
      ", gravity: [0, 0, -9.81], domain: {min: [-0.11, -0.01, -0.11], max: [0.11, 0.01, 0.11]}}\n"
      "species: [{name: g, density: 2500}]\n" + law() + sphereAt(-(drum - kR + kOverlap)) +
      "walls:\n  - {type: cylinder, species: g, point: [0, 0, 0], axis: [0, 1, 0], radius: 0.1, "
      "angular_velocity: [0, -1, 0]}\n";
  RunPlan plan = test::planFromYaml("drum_drag", text);
  const Expected e;
  ASSERT_NEAR(plan.simulation->walls()[0]->velocityAt(Vec3(0, 0, -drum)).x(), kV, 1e-15);
  const Watched r = watch(*plan.simulation, e.tStar + 3e-3, e, [](const Vec3& x) { return Vec3(x.x(), 0, x.z()).normalized(); });
  ASSERT_GT(r.tStar, 0) << "the slip never vanished: the drum does not drag the sphere";
  std::printf("[reference] drum: slope %.3e, t* %.3e, slip after %.3e (relative errors)\n",
              r.slopeEarly / (3.5 * kMu * kG) - 1, r.tStar / e.tStar - 1, r.largestSlipAfter / kV);
  const double theta = 2 * kV * kV / (49 * kMu * kG) / (drum - kR);
  const double curvature = theta / (3.5 * kMu) + std::pow(2 * kV / 7, 2) / (kG * (drum - kR));
  EXPECT_NEAR(r.slopeEarly / (3.5 * kMu * kG), 1.0, 2 * e.lever + curvature);
  EXPECT_NEAR(r.tStar, e.tStar, e.elasticDelay + (e.lever + curvature) * e.tStar + kDt);
  // Then the contact point moves with the drum's surface (Omega Rd), up to the tangential spring's swing.
  EXPECT_LT(r.largestSlipAfter, 1.1 * 3.5 * kMu * kG / e.omegaT);
}

// A turntable (a plane spinning about its normal) with a sphere at its axis spinning with it: a rigid co-rotation,
// no relative motion at the contact, so neither torsion nor rolling resistance acts and the spin stays (it did
// not when wall contacts took the particle's spin relative to a wall at rest).
TEST(ReferenceMovingWalls, SphereCoRotatingWithATurntableFeelsNoResistance) {
  const std::string text =
      "simulation: {end_time: 1, time_step: " + std::to_string(kDt) +
      ", gravity: [0, 0, -9.81], domain: {min: [-0.01, -0.01, -0.01], max: [0.01, 0.01, 0.01]}}\n"
      "species: [{name: g, density: 2500}]\n" + law() +
      "    rolling: {type: spring_dashpot_slider, stiffness: 100, friction: 0.1}\n"
      "    torsion: {type: spring_dashpot_slider, stiffness: 1e-5, damping: 1e-9, friction: 0.1}\n" +
      "particles:\n  - {type: particle, species: g, radius: 0.001, position: [0, 0, " + std::to_string(kR - kOverlap) +
      "], angular_velocity: [0, 0, 20]}\n"
      "walls:\n  - {type: plane, species: g, point: [0, 0, 0], normal: [0, 0, 1], angular_velocity: [0, 0, 20]}\n";
  RunPlan plan = test::planFromYaml("turntable", text);
  Simulation& s = *plan.simulation;
  while (s.time() < 0.05) s.step();
  EXPECT_NEAR(s.particles().angularVelocity[0].z(), 20, 1e-9);
  EXPECT_LT(s.particles().position[0].head<2>().norm(), 1e-12);
}
