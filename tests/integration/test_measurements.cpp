// Measurements of the contacts and of a flow (protocol/contact_measurements.cpp, flow_measurements.cpp) and the
// centre of volume, each against a value worked out by hand: a resting bead's spring energy, the weight a
// column carries, a lattice moving at constant speed through a plane, hand-placed fronts.
#include <gtest/gtest.h>

#include <cmath>

#include "case_helpers.hpp"
#include "io/binary_stream.hpp"

namespace dpm {
namespace {

constexpr double kG = 9.81;

std::string scene(const std::string& dt, const std::string& gravity, const std::string& law, const std::string& rest) {
  return "simulation:\n  end_time: 1 s\n  time_step: " + dt + "\n  domain: {min: [-0.05, -0.05, -0.05], max: [0.05, 0.05, 0.05]}\n"
         "  gravity: " + gravity + "\nspecies:\n  - {name: g, density: 2500}\n  - {name: heavy, density: 7500}\n"
         "contact_laws:\n  - normal: " + law + "\n" + rest;
}

using test::stepTo;

double value(const Simulation& s, std::size_t k) { return s.protocol()->measurements()[k]->value(s); }

double beadMass(double density, double radius) { return density * 4.0 / 3.0 * M_PI * radius * radius * radius; }

TEST(Measurements, ElasticEnergyOfABeadRestingOnAPlaneIsWeightSquaredOverTwiceTheStiffness) {
  // A linear spring k carries the weight m g at rest with an overlap m g / k: stored energy (m g)^2 / (2 k). The
  // dashpot (damping 0.1 N s/m, 1/e time 2 m / c = 0.2 ms) has taken the bounce after 20 ms: left ~ e^-100.
  const std::string yaml = scene("1e-5 s", "[0, 0, -9.81]", "{type: linear_spring_dashpot, stiffness: 1000, damping: 0.1}",
                                 "particles:\n  - {type: particle, species: g, position: [0, 0, 0.001], radius: 1 mm}\n"
                                 "walls:\n  - {type: plane, species: g, point: [0, 0, 0], normal: [0, 0, 1]}\n"
                                 "measurements:\n  - {name: stored, type: elastic_energy}\n");
  RunPlan plan = test::planFromYaml("elastic_energy", yaml);
  Simulation& s = *plan.simulation;
  stepTo(s, 2000);
  const double weight = beadMass(2500, 1e-3) * kG, expected = weight * weight / (2 * 1000);
  EXPECT_NEAR(value(s, 0), expected, 1e-6 * expected);
}

TEST(Measurements, TheStressUnderAColumnIsTheWeightAbovePerArea) {
  // Four frictionless beads (r = 1 mm) stacked on a floor: the floor carries 4 m g, the contact between the
  // first and second bead 3 m g. The stress of a box of cross-section A whose height h is the branch vector's
  // length (r - overlap / 2 for the floor contact, 2 r - overlap for a pair) is F / A less the overlap's share
  // (overlap / 2 r ~ 2e-4 for 4 m g / k): compressive positive. Within 1e-3 of F / A. No shear stress.
  std::string particles = "particles:\n";
  for (int k = 0; k < 4; ++k)
    particles += "  - {type: particle, species: g, position: [0, 0, " + std::to_string(1 + 2 * k) + " mm], radius: 1 mm}\n";
  const std::string yaml = scene(
      "1e-5 s", "[0, 0, -9.81]", "{type: linear_spring_dashpot, stiffness: 1000, damping: 0.1}",
      particles + "walls:\n  - {type: plane, species: g, point: [0, 0, 0], normal: [0, 0, 1]}\n"
                  "measurements:\n"
                  "  - {name: floor, type: stress, component: zz, region: {min: [-1 mm, -1 mm, -0.5 mm], max: [1 mm, 1 mm, 0.5 mm]}}\n"
                  "  - {name: second, type: stress, component: zz, region: {min: [-1 mm, -1 mm, 1.2 mm], max: [1 mm, 1 mm, 3.2 mm]}}\n"
                  "  - {name: sideways, type: stress, component: xz, region: {min: [-1 mm, -1 mm, 1.2 mm], max: [1 mm, 1 mm, 3.2 mm]}}\n");
  RunPlan plan = test::planFromYaml("stress_column", yaml);
  Simulation& s = *plan.simulation;
  stepTo(s, 5000);
  const double weight = beadMass(2500, 1e-3) * kG, area = 4e-6;
  EXPECT_NEAR(value(s, 0), 4 * weight / area, 1e-3 * 4 * weight / area);
  EXPECT_NEAR(value(s, 1), 3 * weight / area, 1e-3 * 3 * weight / area);
  EXPECT_NEAR(value(s, 2), 0.0, 1e-9 * weight / area);
}

TEST(Measurements, TheStressBranchIsTheCentresDistanceWhenAStartOffsetTakesPartOfTheOverlap) {
  // A bead resting on another that it overlaps by delta0 = 0.2 mm at the start (simulation.initial_overlap, force
  // zero at the start): the spring carries m g with an overlap delta0 + m g / k, so the centres are
  // l = 2 r - delta0 - m g / k apart, and a box around the contact (no centre inside) reads m g l / V. A branch
  // taken from the overlap the law sees (without delta0) would be 11% long.
  const std::string yaml =
      "simulation:\n  end_time: 1 s\n  time_step: 1e-5 s\n  domain: {min: [-0.05, -0.05, -0.05], max: [0.05, 0.05, 0.05]}\n"
      "  gravity: [0, 0, -9.81]\n  initial_overlap: {allow: 0.25, force_at_start: zero}\n"
      "species:\n  - {name: g, density: 2500}\ncontact_laws:\n"
      "  - normal: {type: linear_spring_dashpot, stiffness: 1000, damping: 0.1}\n"
      "particles:\n  - {type: particle, species: g, position: [0, 0, 1 mm], radius: 1 mm}\n"
      "  - {type: particle, species: g, position: [0, 0, 2.8 mm], radius: 1 mm}\n"
      "walls:\n  - {type: plane, species: g, point: [0, 0, 0], normal: [0, 0, 1]}\n"
      "measurements:\n  - {name: pair, type: stress, component: zz, region: {min: [-1 mm, -1 mm, 1.2 mm], max: [1 mm, 1 mm, 2.6 mm]}}\n";
  RunPlan plan = test::planFromYaml("stress_offset", yaml);
  Simulation& s = *plan.simulation;
  stepTo(s, 5000);
  const double weight = beadMass(2500, 1e-3) * kG, branch = 2e-3 - 0.2e-3 - weight / 1000;
  const double volume = 2e-3 * 2e-3 * 1.4e-3, expected = weight * branch / volume;
  EXPECT_NEAR(value(s, 0), expected, 1e-4 * expected);
}

TEST(Measurements, AStressCountsTheKineticPartAboutTheMeanVelocity) {
  // Two beads apart, no gravity, no contacts: velocities +v and -v along x about a mean of (0, 0, u): sigma_xx =
  // 2 m v^2 / V exactly, sigma_zz = 0 (the common drift u is not a stress).
  const std::string yaml = scene(
      "1e-5 s", "[0, 0, 0]", "{type: linear_spring_dashpot, stiffness: 1000, damping: 0.1}",
      "particles:\n  - {type: particle, species: g, position: [-0.01, 0, 0], radius: 1 mm, velocity: [0.5, 0, 0.25]}\n"
      "  - {type: particle, species: g, position: [0.01, 0, 0], radius: 1 mm, velocity: [-0.5, 0, 0.25]}\n"
      "measurements:\n  - {name: xx, type: stress, component: xx, region: {min: [-0.02, -0.02, -0.02], max: [0.02, 0.02, 0.02]}}\n"
      "  - {name: zz, type: stress, component: zz, region: {min: [-0.02, -0.02, -0.02], max: [0.02, 0.02, 0.02]}}\n");
  RunPlan plan = test::planFromYaml("stress_kinetic", yaml);
  const Simulation& s = *plan.simulation;
  const double m = beadMass(2500, 1e-3), volume = 0.04 * 0.04 * 0.04;
  EXPECT_NEAR(value(s, 0), 2 * m * 0.25 / volume, 1e-12 * m / volume);
  EXPECT_NEAR(value(s, 1), 0.0, 1e-12 * m / volume);
}

// Two columns of three beads 2 mm apart moving down at 0.1 m/s without gravity, 1.3 mm above the plane z = 0:
// every 200 steps (0.02 s, one spacing) exactly one bead of each column crosses it. The window is a thin box
// about the plane around one column: what counts is where a path meets the plane, not where the bead is now.
std::string fluxCase() {
  std::string particles = "particles:\n";
  for (const char* x : {"0", "0.01"})
    for (int k = 0; k < 3; ++k)
      particles += std::string("  - {type: particle, species: g, position: [") + x + ", 0, " +
                   std::to_string(1.3 + 2 * k) + " mm], radius: 0.5 mm, velocity: [0, 0, -0.1]}\n";
  return scene("1e-4 s", "[0, 0, 0]", "{type: linear_spring_dashpot, stiffness: 0.1}",  // soft: they never touch
               particles + "measurements:\n  - {name: down, type: mass_flux, point: [0, 0, 0], normal: [0, 0, 1]}\n"
                           "  - {name: window, type: mass_flux, point: [0, 0, 0], normal: [0, 0, -1], "
                           "region: {min: [-0.005, -0.005, -0.1 mm], max: [0.005, 0.005, 0.1 mm]}}\n");
}

TEST(Measurements, TheMassFluxThroughAPlaneIsTheMassCrossedOverTheInterval) {
  RunPlan plan = test::planFromYaml("mass_flux", fluxCase());
  Simulation& s = *plan.simulation;
  const double m = beadMass(2500, 0.5e-3), interval = 200 * 1e-4;
  s.ensureForces();
  EXPECT_EQ(value(s, 0), 0.0) << "no interval yet";
  value(s, 1);
  for (long step : {200, 400, 600}) {
    stepTo(s, step);
    EXPECT_NEAR(value(s, 0), -2 * m / interval, 1e-9 * m / interval) << "at step " << step;  // downward: negative
    EXPECT_EQ(value(s, 0), value(s, 0)) << "a second evaluation in the same step gives the same value";
    EXPECT_NEAR(value(s, 1), m / interval, 1e-9 * m / interval) << "only the column in the window, counted along -z";
  }
  stepTo(s, 800);
  EXPECT_EQ(value(s, 0), 0.0) << "all beads are through";
}

TEST(Measurements, AMassFluxCountsAWrapAcrossAPeriodicFaceAndLongMovesOnClosedAxes) {
  // No gravity, periodic in x: a bead at x = 45 mm moving at +0.1 m/s crosses the face x = +-50 mm at t = 0.05 s;
  // a plane on the face (at -50 mm, the image of +50 mm) counts it once: m / 0.1 s over the first 0.1 s. Another
  // bead moves 40 mm along z through z = 0 in the same 0.1 s in a domain only 100 mm tall: a closed axis has no
  // limit on a move's length. A plane at x = 0 is crossed by neither.
  const std::string yaml = scene(
      "1e-5 s", "[0, 0, 0]", "{type: linear_spring_dashpot, stiffness: 10, damping: 1e-3}",
      "boundaries:\n  - {type: periodic, axis: x}\n"
      "particles:\n  - {type: particle, species: g, position: [0.045, 0, 0.03], radius: 0.5 mm, velocity: [0.1, 0, 0]}\n"
      "  - {type: particle, species: g, position: [0.01, 0.02, -0.02], radius: 0.5 mm, velocity: [0, 0, 0.4]}\n"
      "measurements:\n  - {name: face, type: mass_flux, point: [-0.05, 0, 0], normal: [1, 0, 0]}\n"
      "  - {name: middle, type: mass_flux, point: [0, 0, 0], normal: [1, 0, 0]}\n"
      "  - {name: up, type: mass_flux, point: [0, 0, 0], normal: [0, 0, 1]}\n");
  RunPlan plan = test::planFromYaml("mass_flux_periodic", yaml);
  Simulation& s = *plan.simulation;
  s.ensureForces();
  for (std::size_t k = 0; k < 3; ++k) value(s, k);
  stepTo(s, 10000);
  const double m = beadMass(2500, 0.5e-3), rate = m / (10000 * 1e-5);
  EXPECT_NEAR(value(s, 0), rate, 1e-9 * rate);
  EXPECT_EQ(value(s, 1), 0.0);
  EXPECT_NEAR(value(s, 2), rate, 1e-9 * rate);
}

TEST(Measurements, AMassFluxPlaneObliqueToAPeriodicAxisIsRefused) {
  const std::string yaml = scene(
      "1e-5 s", "[0, 0, 0]", "{type: linear_spring_dashpot, stiffness: 10, damping: 1e-3}",
      "boundaries:\n  - {type: periodic, axis: x}\n"
      "particles:\n  - {type: particle, species: g, position: [0, 0, 0], radius: 0.5 mm}\n"
      "measurements:\n  - {name: f, type: mass_flux, point: [0, 0, 0], normal: [1, 0, 1]}\n");
  const std::string problem = test::buildProblem("mass_flux_oblique", yaml);
  EXPECT_NE(problem.find("normal to that axis"), std::string::npos) << problem;
}

TEST(Measurements, AMassFluxIntervalSpanningACheckpointContinuesBitForBit) {
  const std::string yaml = fluxCase();
  auto run = [&](Simulation& s, long restartAt, const std::string* state) {
    if (state) {
      BinaryReader in(*state, "state");
      s.restoreState(in);
    } else {
      stepTo(s, 200);
      value(s, 0);  // the interval the checkpoint at `restartAt` lies in begins here
    }
    return test::stateAfter(s, restartAt);
  };
  RunPlan straight = test::planFromYaml("mass_flux_restart", yaml);
  run(*straight.simulation, 300, nullptr);
  stepTo(*straight.simulation, 400);
  const double expected = value(*straight.simulation, 0);
  RunPlan first = test::planFromYaml("mass_flux_restart", yaml);
  const std::string at300 = run(*first.simulation, 300, nullptr);
  RunPlan second = test::planFromYaml("mass_flux_restart", yaml);
  run(*second.simulation, 300, &at300);
  stepTo(*second.simulation, 400);
  EXPECT_EQ(value(*second.simulation, 0), expected);
  EXPECT_NE(expected, 0.0);
}

TEST(Measurements, AFrontIsTheLargestHeightPerBinThenAStatisticOverTheBins) {
  // Bins of 1 cm along x from the domain's face at -0.05: fronts 0.02 (bin 0, two beads), 0.03 (bin 2), 0.005
  // (bin 5); a 'heavy' bead in bin 7 is not selected.
  const std::string beads =
      "particles:\n  - {type: particle, species: g, position: [-0.045, 0, 0.01], radius: 1 mm}\n"
      "  - {type: particle, species: g, position: [-0.045, 0, 0.02], radius: 1 mm}\n"
      "  - {type: particle, species: g, position: [-0.025, 0, 0.03], radius: 1 mm}\n"
      "  - {type: particle, species: g, position: [0.005, 0, 0.005], radius: 1 mm}\n"
      "  - {type: particle, species: heavy, position: [0.025, 0, 0.04], radius: 1 mm}\n";
  std::string measurements = "measurements:\n";
  for (const char* statistic : {"max", "mean", "min", "std"})
    measurements += std::string("  - {name: front_") + statistic + ", type: front_position, species: [g], component: z, "
                    "bin_axis: x, bin_width: 1 cm, statistic: " + statistic + "}\n";
  measurements += "  - {name: none, type: front_position, component: z, bin_axis: x, bin_width: 1 cm, "
                  "region: {min: [0.04, -0.01, -0.01], max: [0.05, 0.01, 0.01]}}\n";
  RunPlan plan = test::planFromYaml(
      "front", scene("1e-4 s", "[0, 0, 0]", "{type: linear_spring_dashpot, stiffness: 0.1}", beads + measurements));
  const Simulation& s = *plan.simulation;
  const double mean = (0.02 + 0.03 + 0.005) / 3;
  const double std = std::sqrt((std::pow(0.02 - mean, 2) + std::pow(0.03 - mean, 2) + std::pow(0.005 - mean, 2)) / 3);
  EXPECT_DOUBLE_EQ(value(s, 0), 0.03);
  EXPECT_NEAR(value(s, 1), mean, 1e-15);
  EXPECT_DOUBLE_EQ(value(s, 2), 0.005);
  EXPECT_NEAR(value(s, 3), std, 1e-15);
  EXPECT_TRUE(std::isnan(value(s, 4))) << "no bin holds a particle";
}

TEST(Measurements, TheCentreOfVolumeDiffersFromTheCentreOfMassWhenDensitiesDiffer) {
  // Equal beads at x = 0 (2500 kg/m^3) and x = 0.01 (7500): centre of mass at 0.0075, of volume at 0.005.
  const std::string yaml = scene(
      "1e-4 s", "[0, 0, 0]", "{type: linear_spring_dashpot, stiffness: 0.1}",
      "particles:\n  - {type: particle, species: g, position: [0, 0, 0], radius: 1 mm}\n"
      "  - {type: particle, species: heavy, position: [0.01, 0, 0], radius: 1 mm}\n"
      "measurements:\n  - {name: xm, type: centre_of_mass, component: x}\n"
      "  - {name: xv, type: centre_of_mass, component: x, weight: volume}\n");
  RunPlan plan = test::planFromYaml("centre_of_volume", yaml);
  EXPECT_NEAR(value(*plan.simulation, 0), 0.0075, 1e-15);
  EXPECT_NEAR(value(*plan.simulation, 1), 0.005, 1e-15);
}

TEST(Measurements, BadMeasurementsAreNamed) {
  const auto message = [](const std::string& measurement) {
    return test::buildProblem("measurement_bad", scene("1e-4 s", "[0, 0, 0]", "{type: linear_spring_dashpot, stiffness: 0.1}",
                                                       "particles:\n  - {type: particle, species: g, position: [0, 0, 0], "
                                                       "radius: 1 mm}\nmeasurements:\n  - " + measurement + "\n"));
  };
  EXPECT_NE(message("{name: f, type: front_position, component: z, bin_axis: z, bin_width: 1 cm}")
                .find("'bin_axis' must differ from 'component'"),
            std::string::npos);
  EXPECT_NE(message("{name: q, type: mass_flux, point: [0, 0, 0], normal: [0, 0, 0]}").find("the normal must not be zero"),
            std::string::npos);
  EXPECT_EQ(message("{name: s, type: stress, component: zz, region: {type: sphere, centre: [0, 0, 0], radius: 1 cm}}"),
            "accepted") << "a sphere's volume is exact";
}

}  // namespace
}  // namespace dpm
