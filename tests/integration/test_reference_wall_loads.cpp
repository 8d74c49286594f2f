// The force and torque a wall reports (Wall::force, Wall::torque about Wall::reference) against the momentum and
// angular momentum the particles gain: Newton's third law for the contacts, and Euler's second law of motion
// dL/dt = sum of the torques about a fixed point (any mechanics text, e.g. Goldstein, "Classical Mechanics",
// sec. 1.2), with L = sum (x - ref) x m v + I w.
//
// Why the tolerance is round-off: velocity Verlet gives v(n+1) = v(n) + dt (F(n) + F(n+1)) / (2m) and the same
// for w, and with x(n+1) = x(n) + dt v(n+1/2) one finds exactly
//   (x(n+1) x v(n+1)) - (x(n) x v(n)) = dt (x(n+1) x a(n+1) + x(n) x a(n)) / 2,
// so the change of P and L over the run is the trapezoidal sum of the forces and torques of every step, with
// no discretisation error at all. What the particles gained from the wall is therefore the trapezoidal sum of
// minus the wall's reports, to the round-off of some 10^4 additions.
#include <gtest/gtest.h>

#include <cstdio>

#include "case_helpers.hpp"

using namespace dpm;

namespace {
// Five spheres thrown at a static floor with sideways velocities and spins: they bounce, slide and roll
// (friction, so the contacts carry tangential forces and torques). The floor's reference point is off the
// spheres' paths, so that every force has a lever about it. `extraSlots` adds resistance slots to the law.
std::string bouncingCase(const std::string& extraSlots) {
  std::string text =
      "simulation: {end_time: 1, time_step: 5e-6, gravity: [0, 0, -9.81], "
      "domain: {min: [-0.02, -0.02, -0.01], max: [0.02, 0.02, 0.02]}}\n"
      "species: [{name: g, density: 2500}]\n"
      "contact_laws:\n  - normal: {type: linear_spring_dashpot, stiffness: 1000, damping: 0.05}\n"
      "    tangential: {type: linear_coulomb, stiffness: 285.7, friction: 0.4}\n";
  text += extraSlots;
  text +=
      "particles:\n"
      "  - {type: particle, species: g, radius: 1 mm, position: [-8 mm, 0, 2 mm], velocity: [0.1, 0.05, -0.2], angular_velocity: [0, 0, 30]}\n"
      "  - {type: particle, species: g, radius: 1.2 mm, position: [-3 mm, 5 mm, 3 mm], velocity: [-0.05, 0, 0], angular_velocity: [40, -20, 5]}\n"
      "  - {type: particle, species: g, radius: 0.8 mm, position: [2 mm, -5 mm, 1.5 mm], velocity: [0, 0.1, -0.1]}\n"
      "  - {type: particle, species: g, radius: 1 mm, position: [7 mm, 3 mm, 2.5 mm], velocity: [-0.1, -0.1, 0.1], angular_velocity: [-50, 0, 0]}\n"
      "  - {type: particle, species: g, radius: 0.9 mm, position: [5 mm, -9 mm, 1.2 mm], velocity: [0.2, 0, 0], angular_velocity: [0, 60, -10]}\n"
      "walls: [{type: plane, species: g, point: [12 mm, -7 mm, 0], normal: [0, 0, 1]}]\n";
  return text;
}

struct Momenta {
  Vec3 linear = Vec3::Zero(), angular = Vec3::Zero();  // angular about `ref`
};
Momenta momenta(const Simulation& s, const Vec3& ref) {
  const auto& p = s.particles();
  Momenta m;
  for (std::size_t i = 0; i < p.owned(); ++i) {
    m.linear += p.mass(i) * p.velocity[i];
    m.angular += (p.position[i] - ref).cross(p.mass(i) * p.velocity[i]) + p.angularVelocity[i] / p.invInertia[i];
  }
  return m;
}

// What the particles receive at this step: minus the wall's loads, plus gravity's force and torque about ref.
Momenta loads(const Simulation& s, const Vec3& ref) {
  const auto& p = s.particles();
  const Wall& wall = *s.walls()[0];
  Momenta l{-wall.force, -wall.torque};
  for (std::size_t i = 0; i < p.owned(); ++i) {
    const Vec3 weight = p.mass(i) * s.settings().gravity;
    l.linear += weight;
    l.angular += (p.position[i] - ref).cross(weight);
  }
  return l;
}

struct Balance {
  Momenta gained, impulse;  // change of P and L; trapezoidal sum of the loads times dt
  double forceScale = 0, torqueScale = 0;  // sums of |wall load| dt: the sizes that round-off acts on
  long wallContactSteps = 0;
};

Balance run(const std::string& text, const char* name, int steps) {
  RunPlan plan = test::planFromYaml(name, text);
  Simulation& s = *plan.simulation;
  s.ensureForces();
  const Vec3 ref = s.walls()[0]->reference();
  const double dt = s.settings().timeStep;
  Balance b;
  const Momenta before = momenta(s, ref);
  Momenta previous = loads(s, ref);
  for (int n = 0; n < steps; ++n) {
    s.step();
    const Momenta now = loads(s, ref);
    b.impulse.linear += 0.5 * dt * (previous.linear + now.linear);
    b.impulse.angular += 0.5 * dt * (previous.angular + now.angular);
    b.forceScale += dt * s.walls()[0]->force.norm();
    b.torqueScale += dt * s.walls()[0]->torque.norm();
    b.wallContactSteps += s.walls()[0]->force.squaredNorm() > 0;
    previous = now;
  }
  EXPECT_TRUE(s.walls()[0]->reference() == ref) << "the floor is static: L is taken about a fixed point";
  const Momenta after = momenta(s, ref);
  b.gained = {after.linear - before.linear, after.angular - before.angular};
  return b;
}
}  // namespace

TEST(ReferenceWallLoads, WallForceAndTorqueBalanceTheParticlesMomentumAndAngularMomentum) {
  const Balance b = run(bouncingCase(""), "wall_loads", 10000);  // 50 ms: several bounces each, then rolling
  ASSERT_GT(b.wallContactSteps, 1000) << "the spheres must have been on the floor";
  const double linearError = (b.gained.linear - b.impulse.linear).norm() / b.forceScale;
  const double angularError = (b.gained.angular - b.impulse.angular).norm() / b.torqueScale;
  std::printf("[reference] wall loads: force impulse %.3e N s (error %.1e relative), torque impulse %.3e N m s "
              "(error %.1e relative)\n", b.forceScale, linearError, b.torqueScale, angularError);
  EXPECT_LT(linearError, 1e-10);
  EXPECT_LT(angularError, 1e-10);
  // And the check is not empty: the floor's tangential loads and their torques are a sizeable part.
  EXPECT_GT(b.torqueScale, 1e-3 * b.forceScale);
}

// The same with rolling and torsion resistance: their couples act on the particle at the contact without a
// force, so the wall must receive the opposite couple for L to balance.
TEST(ReferenceWallLoads, WallTorqueIncludesTheRollingAndTorsionCouples) {
  const std::string slots =
      "    rolling: {type: spring_dashpot_slider, stiffness: 100, friction: 0.1}\n"
      "    torsion: {type: spring_dashpot_slider, stiffness: 1e-5, friction: 0.1}\n";
  const Balance b = run(bouncingCase(slots), "wall_loads_rolling", 10000);
  ASSERT_GT(b.wallContactSteps, 1000);
  const double linearError = (b.gained.linear - b.impulse.linear).norm() / b.forceScale;
  const double angularError = (b.gained.angular - b.impulse.angular).norm() / b.torqueScale;
  std::printf("[reference] wall loads with rolling/torsion: force error %.1e, torque error %.1e relative\n",
              linearError, angularError);
  EXPECT_LT(linearError, 1e-10);
  EXPECT_LT(angularError, 1e-10);
}
