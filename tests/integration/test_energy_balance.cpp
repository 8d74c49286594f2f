// The energy balance (contact_energy.hpp, docs/energy-balance.md): kinetic + potential + stored + dissipated
// - wall work - inserted + removed - wrapped = at start, each term computed on its own.
//
// Two kinds of checks:
// - analytic references for single terms: the normal dashpot of a linear head-on collision dissipates
//   (1 - e^2) of the relative kinetic energy, e = exp(-pi eta / omega) (e.g. Schwager & Poeschel 2007, or any
//   damped-oscillator text: eta = gn / 2m*, omega^2 = kn/m* - eta^2); an elastic Hertz contact stores the whole
//   impact energy at full compression, (8/15) E* sqrt(R*) d^(5/2) = m* v^2 / 2; a sphere launched without spin on
//   a rough plane loses 1/(1 + a) of its kinetic energy to friction before it rolls, a = m l^2 / I (the billiard
//   ball, Coriolis 1835; a = 5/2 for l = R; see test_reference_moving_walls.cpp);
// - the whole balance on scenes where each term is large (moving walls, a rotating drum with couples, a delete
//   box, insertion, a periodic axis along gravity), within a bound derived from the time step.
//
// The bound. Velocity Verlet evaluates velocity-dependent forces with the half-step velocity, dt/2 late, and a
// spring's increment v dt with the same lag: each term that flows through a contact is in error by at most
// (omega dt / 2) of itself, omega = pi / t_c the fastest contact frequency. Summed over the terms that flow
// (dissipated + stored + |wall work|), the balance error is below (pi/2)(dt/t_c) x that flow per term; we
// allow twice that, pi (dt/t_c) x flow, and check that it is first order: halving dt at least nearly halves it.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <iterator>

#include "case_helpers.hpp"

using namespace dpm;

namespace {

double flowThroughContacts(const Simulation& s) {
  const ContactEnergyLedger& c = s.contactEnergy();
  return c.dissipated() + std::abs(c.stored()) + std::abs(c.storedAtStart) + std::abs(s.energyBalance().wallWork);
}

double balanceError(const Simulation& s) { return auditedBalanceError(s.energyBalance(), s.contactEnergy()); }

std::string twoSpheres(double r1, double r2, double gap, double v) {
  char text[400];
  std::snprintf(text, sizeof text,
                "particles:\n  - {type: particle, species: g, radius: %.17g, position: [0, 0, 0], velocity: [%.17g, 0, 0]}\n"
                "  - {type: particle, species: g, radius: %.17g, position: [%.17g, 0, 0]}\n",
                r1, v, r2, r1 + r2 + gap);
  return text;
}

constexpr double kDensity = 2500;
double sphereMass(double r) { return kDensity * 4.0 / 3.0 * M_PI * r * r * r; }

}  // namespace

// Linear spring-dashpot, radii 1 mm and 2 mm (masses 1:8): the dashpot's audited dissipation against
// (1 - e^2) m* v^2 / 2 with the analytic restitution; the engine's own restitution against the same e.
TEST(EnergyBalance, LinearHeadOnCollisionDissipatesOneMinusESquared) {
  const double r1 = 1e-3, r2 = 2e-3, v = 0.1, kn = 1000, gn = 0.01;
  const double m1 = sphereMass(r1), m2 = sphereMass(r2), reduced = m1 * m2 / (m1 + m2);
  const double eta = gn / (2 * reduced), omega = std::sqrt(kn / reduced - eta * eta);
  const double e = std::exp(-M_PI * eta / omega), tc = M_PI / omega, dt = tc / 400;
  const std::string text = "simulation: {end_time: 1, time_step: " + std::to_string(dt) +
                           ", domain: {min: [-0.01, -0.01, -0.01], max: [0.02, 0.01, 0.01]}}\n"
                           "species: [{name: g, density: 2500}]\n"
                           "contact_laws:\n  - normal: {type: linear_spring_dashpot, stiffness: 1000, damping: 0.01}\n" +
                           twoSpheres(r1, r2, 1e-5, v) + "outputs: [{type: energy_balance}]\n";
  RunPlan plan = test::planFromYaml("balance_linear", text);
  Simulation& s = *plan.simulation;
  ASSERT_TRUE(s.settings().energyAudit);
  const double impact = 0.5 * reduced * v * v;
  while (s.time() < 1e-4 / v + 2 * tc) s.step();
  const auto& p = s.particles();
  const double restitution = (p.velocity[1].x() - p.velocity[0].x()) / v;
  const double dissipated = s.contactEnergy().dissipatedNormal;
  std::printf("[reference] linear collision: e %.6f (analytic %.6f), dissipated %.6e J (analytic %.6e)\n", restitution, e,
              dissipated, (1 - e * e) * impact);
  ASSERT_GT(e, 0.5);
  ASSERT_LT(e, 0.95);  // a collision whose dissipation is a large term
  EXPECT_NEAR(restitution, e, M_PI * dt / tc);
  EXPECT_NEAR(dissipated, (1 - e * e) * impact, M_PI * dt / tc * impact);
  EXPECT_EQ(s.contactEnergy().stored(), 0.0) << "the contact ended";
  EXPECT_LT(std::abs(balanceError(s)), M_PI * dt / tc * impact);
}

// The same collision with clamp_tensile: the dashpot's work and, after the force reaches zero with the overlap
// still positive, the spring energy the clamp takes, against (1 - e*^2) m* v^2 / 2 with the clamped restitution
// e* of Schwager & Poeschel (Granular Matter 9, 2007; test_reference_collisions.cpp derives it).
TEST(EnergyBalance, ClampedLinearCollisionDissipatesOneMinusTheClampedRestitutionSquared) {
  const double r1 = 1e-3, r2 = 2e-3, v = 0.1, kn = 1000, gn = 0.01;
  const double m1 = sphereMass(r1), m2 = sphereMass(r2), reduced = m1 * m2 / (m1 + m2);
  const double eta = gn / (2 * reduced), omega = std::sqrt(kn / reduced - eta * eta);
  const double wt = M_PI - std::atan(2 * eta * omega / (omega * omega - eta * eta));
  const double e = std::exp(-eta * wt / omega) * (-std::cos(wt) + eta / omega * std::sin(wt));
  const double tc = M_PI / omega, dt = tc / 400;
  const std::string text = "simulation: {end_time: 1, time_step: " + std::to_string(dt) +
                           ", domain: {min: [-0.01, -0.01, -0.01], max: [0.02, 0.01, 0.01]}}\n"
                           "species: [{name: g, density: 2500}]\n"
                           "contact_laws:\n  - normal: {type: linear_spring_dashpot, stiffness: 1000, damping: 0.01, "
                           "clamp_tensile: true}\n" +
                           twoSpheres(r1, r2, 1e-5, v) + "outputs: [{type: energy_balance}]\n";
  RunPlan plan = test::planFromYaml("balance_clamped", text);
  Simulation& s = *plan.simulation;
  const double impact = 0.5 * reduced * v * v;
  while (s.time() < 1e-4 / v + 2 * tc) s.step();
  const auto& p = s.particles();
  const double restitution = (p.velocity[1].x() - p.velocity[0].x()) / v;
  const double dissipated = s.contactEnergy().dissipatedNormal;
  std::printf("[reference] clamped collision: e %.6f (analytic %.6f), dissipated %.6e J (analytic %.6e)\n",
              restitution, e, dissipated, (1 - e * e) * impact);
  EXPECT_NEAR(restitution, e, M_PI * dt / tc);
  EXPECT_NEAR(dissipated, (1 - e * e) * impact, M_PI * dt / tc * impact);
  EXPECT_EQ(s.contactEnergy().stored(), 0.0) << "the contact ended";
  EXPECT_LT(std::abs(balanceError(s)), M_PI * dt / tc * impact);
}

// An elastic Hertz sphere (restitution 1) thrown at a plane: at full compression the audited elastic energy is
// the whole kinetic energy; after the rebound it is all kinetic again.
TEST(EnergyBalance, ElasticHertzContactStoresTheImpactEnergyAtFullCompression) {
  const double r = 1e-3, v = 0.5, m = sphereMass(r);
  const std::string text =
      "simulation: {end_time: 1, domain: {min: [-0.01, -0.01, -0.01], max: [0.01, 0.01, 0.01]}}\n"
      "species: [{name: g, density: 2500, youngs_modulus: 1e7, poisson_ratio: 0.3}]\n"
      "contact_laws:\n  - normal: {type: hertz, restitution: 1, design_speed: 0.5}\n"
      "particles:\n  - {type: particle, species: g, radius: 0.001, position: [0, 0, 0.00101], velocity: [0, 0, -0.5]}\n"
      "walls:\n  - {type: plane, species: g, point: [0, 0, 0], normal: [0, 0, 1]}\n"
      "outputs: [{type: energy_balance}]\n";
  RunPlan plan = test::planFromYaml("balance_hertz", text);
  Simulation& s = *plan.simulation;
  const double impact = 0.5 * m * v * v, dt = s.settings().timeStep;
  double largestStored = 0, kineticThen = 0;
  while (s.particles().velocity[0].z() < 0 || s.contactEnergy().stored() > 0) {
    s.step();
    if (s.contactEnergy().stored() > largestStored) largestStored = s.contactEnergy().stored(), kineticThen = s.kineticEnergy();
    ASSERT_LT(s.time(), 0.01) << "no rebound";
  }
  // The step nearest full compression misses it by < dt/2: KE there is below (omega dt / 2)^2 of the impact.
  const double tc = 2.868 * std::pow(m * m / (r * std::pow(1e7 / (1 - 0.09), 2) * v), 0.2);
  const double miss = std::pow(M_PI * dt / (2 * tc), 2) * impact;
  std::printf("[reference] Hertz: stored at compression %.6e J of %.6e, KE then %.2e, dt = t_c/%.0f\n", largestStored,
              impact, kineticThen, tc / dt);
  EXPECT_NEAR(largestStored, impact, miss + M_PI * dt / tc * impact);
  EXPECT_NEAR(s.kineticEnergy(), impact, M_PI * dt / tc * impact);
  EXPECT_NEAR(s.contactEnergy().dissipated(), 0.0, 1e-12 * impact);
}

// A sphere launched at V without spin on a rough plane slides, then rolls: friction takes 1/(1 + a) of its
// kinetic energy, a = m l^2 / I with the engine's lever l = R - overlap/2.
TEST(EnergyBalance, SlidingSphereLosesTheBilliardBallShareToFriction) {
  const double r = 1e-3, m = sphereMass(r), kn = 1000, kt = 285.7, mu = 0.5, g = 9.81, V = 0.1;
  const double overlap = m * g / kn, lever = r - 0.5 * overlap, a = m * lever * lever / (0.4 * m * r * r);
  const double tc = M_PI * std::sqrt(m / kn), dt = tc / 64;
  char text[1200];
  std::snprintf(text, sizeof text,
                "simulation: {end_time: 1, time_step: %.17g, gravity: [0, 0, -9.81], domain: {min: [-0.05, -0.01, -0.01], "
                "max: [0.05, 0.01, 0.01]}}\nspecies: [{name: g, density: 2500}]\n"
                "contact_laws:\n  - normal: {type: linear_spring_dashpot, stiffness: 1000, damping: 0.02}\n"
                "    tangential: {type: linear_coulomb, stiffness: 285.7, friction: 0.5}\n"
                "particles:\n  - {type: particle, species: g, radius: 0.001, position: [-0.04, 0, %.17g], velocity: [0.1, 0, 0]}\n"
                "walls:\n  - {type: plane, species: g, point: [0, 0, 0], normal: [0, 0, 1]}\n"
                "outputs: [{type: energy_balance}]\n",
                dt, r - overlap);
  RunPlan plan = test::planFromYaml("balance_billiard", text);
  Simulation& s = *plan.simulation;
  const double kinetic0 = 0.5 * m * V * V;
  while (s.time() < 3 * 2 * V / (7 * mu * g)) s.step();  // three times the slip time
  const ContactEnergyLedger& c = s.contactEnergy();
  // What stays in the stuck spring oscillates between it and the sphere: at most (mu m g)^2 / 2kt.
  const double spring = std::pow(mu * m * g, 2) / (2 * kt);
  std::printf("[reference] billiard: friction took %.6e J, expected %.6e (a = %.6f), spring now %.2e\n",
              c.dissipatedTangential, kinetic0 / (1 + a), a, c.tangential);
  EXPECT_NEAR(c.dissipatedTangential, kinetic0 / (1 + a), spring + M_PI * dt / tc * kinetic0);
  EXPECT_LT(std::abs(balanceError(s)), M_PI * dt / tc * flowThroughContacts(s));
}

namespace {

// A scene where every term is large, at two time steps: the error within the bound, and first order.
struct Scene {
  std::string name, text;  // `text` holds TIME_STEP where the step goes
  double contactDuration;  // the shortest in the scene, from its parameters
  double endTime;
};

struct Measured {
  double error, flow, dt;
  EnergyBalance energy;
  ContactEnergyLedger contacts;
};

Measured runScene(const Scene& scene, double dt) {
  std::string text = scene.text;
  text.replace(text.find("TIME_STEP"), 9, std::to_string(dt));
  RunPlan plan = test::planFromYaml(scene.name, text);
  Simulation& s = *plan.simulation;
  while (s.time() < scene.endTime) s.step();
  return {std::abs(balanceError(s)), flowThroughContacts(s), dt, s.energyBalance(), s.contactEnergy()};
}

// Returns the run at dt, for the checks that the scene has the terms it was made for.
Measured expectBalanceCloses(const Scene& scene, double dt) {
  const Measured coarse = runScene(scene, dt), fine = runScene(scene, dt / 2);
  for (const Measured& m : {coarse, fine}) {
    const double bound = M_PI * m.dt / scene.contactDuration * m.flow;
    std::printf("[reference] %s, dt = t_c/%.0f: balance error %.3e J of %.3e J through contacts (bound %.3e); "
                "dissipated n %.2e t %.2e r %.2e o %.2e, walls %.2e, inserted %.2e, removed %.2e, wrapped %.2e\n",
                scene.name.c_str(), scene.contactDuration / m.dt, m.error, m.flow, bound, m.contacts.dissipatedNormal,
                m.contacts.dissipatedTangential, m.contacts.dissipatedRolling, m.contacts.dissipatedTorsion,
                m.energy.wallWork, m.energy.inserted, m.energy.removed, m.energy.wrapped);
    EXPECT_LT(m.error, bound) << scene.name << " at dt = " << m.dt;
  }
  EXPECT_LT(fine.error, 0.7 * coarse.error) << scene.name << ": the error does not fall with the time step";
  return coarse;
}

}  // namespace

// Moving walls doing work (a conveyor floor, a descending lid), a periodic axis with gravity along it, rate
// insertion and a delete box, frictional contacts with rolling resistance: tests/cli/cases/restart_mix.yaml.
TEST(EnergyBalance, ClosesWithMovingWallsPeriodicWrapInsertionAndRemoval) {
  std::ifstream in(test::sourceDir() / "tests/cli/cases/restart_mix.yaml");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  text.replace(text.find("time_step: 1e-5 s"), 17, "time_step: TIME_STEP");
  text.replace(text.find("end_time: 0.06 s"), 16, "end_time: 0.03 s");
  text.replace(text.find("checkpoint:"), std::string::npos, "");
  text.replace(text.find("outputs:"), std::string::npos, "outputs: [{type: energy_balance}]\n");
  // t_c = pi sqrt(m*/kn) for the lightest pair: two 0.7 mm spheres of 1200 kg/m^3 (species b's smallest is
  // 0.75 mm - 4 std, cut at 0.55 mm: taken as the bound).
  const double m = 1200 * 4.0 / 3.0 * M_PI * std::pow(0.55e-3, 3);
  expectBalanceCloses({"balance_mix", text, M_PI * std::sqrt(0.5 * m / 250), 0.03}, 1e-5);
}

// A bed dropped into a box whose floor half is an outflow: the delete box carries out a large share of the
// energy while the other half settles on the floor.
TEST(EnergyBalance, ClosesWhenADeleteBoxRemovesMuchOfTheEnergy) {
  const std::string text =
      "simulation: {end_time: 1, time_step: TIME_STEP, gravity: [0, 0, -9.81], seed: 3, "
      "domain: {min: [0, 0, 0], max: [0.02, 0.01, 0.03]}}\n"
      "species: [{name: g, density: 2500}]\n"
      "contact_laws:\n  - normal: {type: linear_spring_dashpot, stiffness: 500, damping: 0.002}\n"
      "    tangential: {type: linear_coulomb, stiffness: 150, friction: 0.4}\n"
      "particles:\n  - {type: random_box, species: g, count: 150, radius: 0.8 mm, random_velocity: 0.1, "
      "region: {min: [0, 0, 0.008], max: [0.02, 0.01, 0.022]}}\n"
      "walls:\n  - {type: plane, species: g, point: [0, 0, 0], normal: [0, 0, 1]}\n"
      "  - {type: plane, species: g, point: [0, 0, 0], normal: [1, 0, 0]}\n"
      "  - {type: plane, species: g, point: [0.02, 0, 0], normal: [-1, 0, 0]}\n"
      "  - {type: plane, species: g, point: [0, 0, 0], normal: [0, 1, 0]}\n"
      "  - {type: plane, species: g, point: [0, 0.01, 0], normal: [0, -1, 0]}\n"
      "boundaries:\n  - {type: delete_box, region: {min: [0, 0, 0], max: [0.01, 0.01, 0.006]}}\n"
      "outputs: [{type: energy_balance}]\n";
  const double m = kDensity * 4.0 / 3.0 * M_PI * std::pow(0.8e-3, 3);
  const Scene scene{"balance_outflow", text, M_PI * std::sqrt(0.5 * m / 500), 0.08};
  const Measured check = expectBalanceCloses(scene, 1e-5);
  EXPECT_GT(check.energy.removed, 0.2 * check.energy.start) << "the delete box should carry out a large share";
}

// Hertz + Mindlin with constant-torque rolling, torsion and adhesion in a rotating drum with end plates: the drum
// works through the contact forces and through the couples; Mindlin's spring stiffens and softens with the overlap.
TEST(EnergyBalance, ClosesInARotatingDrumWithRollingTorsionAndAdhesion) {
  const std::string text =
      "simulation: {end_time: 1, time_step: TIME_STEP, gravity: [0, 0, -9.81], seed: 5, "
      "domain: {min: [-0.021, 0, -0.021], max: [0.021, 0.01, 0.021]}}\n"
      "species: [{name: g, density: 2500, youngs_modulus: 1e6, poisson_ratio: 0.3}]\n"
      "contact_laws:\n  - normal: {type: hertz, restitution: 0.6, design_speed: 0.5}\n"
      "    tangential: {type: mindlin, friction: 0.5}\n"
      "    rolling: {type: constant_torque, friction: 0.05}\n"
      "    torsion: {type: spring_dashpot_slider, stiffness: 1e-6, friction: 0.05}\n"
      "    adhesion: {type: linear_reversible, stiffness: 5, max_force: 1e-4}\n"
      "particles:\n  - {type: random_box, species: g, count: 120, radius: 0.8 mm, random_velocity: 0.05, "
      "region: {min: [-0.012, 0, -0.012], max: [0.012, 0.01, 0.012]}}\n"
      "walls:\n  - {type: cylinder, species: g, point: [0, 0, 0], axis: [0, 1, 0], radius: 0.02, "
      "angular_velocity: [0, 10, 0]}\n"
      "  - {type: plane, species: g, point: [0, 0, 0], normal: [0, 1, 0], angular_velocity: [0, 10, 0]}\n"
      "  - {type: plane, species: g, point: [0, 0.01, 0], normal: [0, -1, 0], angular_velocity: [0, 10, 0]}\n"
      "outputs: [{type: energy_balance}]\n";
  // Hertz at the design speed, the lightest pair (two 0.8 mm spheres): E* = E / 2(1 - nu^2), R* = r/2, m* = m/2.
  const double m = kDensity * 4.0 / 3.0 * M_PI * std::pow(0.8e-3, 3), E = 1e6 / (2 * (1 - 0.09));
  const double tc = 2.868 * std::pow(0.25 * m * m / (0.4e-3 * E * E * 0.5), 0.2);
  const Scene scene{"balance_drum", text, tc, 0.15};
  const Measured check = expectBalanceCloses(scene, tc / 50);
  EXPECT_GT(check.contacts.dissipatedRolling, 0.01 * check.flow) << "rolling resistance should be a large term";
  // A slider without a dashpot only takes energy (with one, the spring reset -(F_max + g v)/k can wind it up
  // against the motion: docs/energy-balance.md).
  EXPECT_GT(check.contacts.dissipatedTorsion, 0) << "torsion should take part";
  EXPECT_LT(check.contacts.adhesion, 0) << "adhesion should hold contacts";
  EXPECT_GT(check.energy.wallWork, 0.2 * check.flow) << "the drum should do work";
}
