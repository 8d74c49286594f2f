// Load-time rules of a scene (issue 10): which species pairs need a law, the resource guard, walls against
// periodic axes. Each test states the rule it guards; the bad-case corpus holds the messages of the CLI.
#include <gtest/gtest.h>

#include <numbers>
#include <string>

#include "case_helpers.hpp"
#include "core/diagnostics.hpp"

using namespace dpm;

namespace {

const std::string kHead =
    "simulation: {end_time: 0.1 s, gravity: [0, 0, -9.81], domain: {min: [0, 0, 0], max: [0.04, 0.04, 0.04]}}\n"
    "species: [{name: al, density: 2700}, {name: steel, density: 7800}]\n";

// The messages of a case that must be refused (empty when it builds).
std::string refusal(const std::string& name, const std::string& yaml, const BuildLimits& limits = {}) {
  try {
    test::planFromYaml(name, yaml, limits);
  } catch (const CaseError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

// A lone particle touches nothing, so it needs no law (issue 10.10), and it falls freely: velocity Verlet is
// exact for constant acceleration, z(t) = z0 - g t^2 / 2, whatever the step.
TEST(SceneRules, OneParticleNeedsNoLawAndFallsFreely) {
  RunPlan plan = test::planFromYaml(
      "one_particle", kHead + "particles: [{type: particle, species: al, position: [0.02, 0.02, 0.03], radius: 1 mm}]\n");
  Simulation& s = *plan.simulation;
  EXPECT_DOUBLE_EQ(s.settings().timeStep, 0.1 / 1000) << "end_time / 1000 when nothing can touch";
  for (int k = 0; k < 40; ++k) s.step();
  const double t = s.time();
  EXPECT_NEAR(s.particles().position[0].z(), 0.03 - 0.5 * 9.81 * t * t, 1e-12);
}

// Two particles of one species can touch each other: the like pair needs a law, and the hint does not
// suggest mixing a pair with itself.
TEST(SceneRules, TwoParticlesOfOneSpeciesNeedTheirLaw) {
  const std::string message = refusal(
      "two_particles", kHead + "particles:\n"
                               "  - {type: particle, species: al, position: [0.01, 0.02, 0.02], radius: 1 mm}\n"
                               "  - {type: particle, species: al, position: [0.03, 0.02, 0.02], radius: 1 mm}\n");
  EXPECT_NE(message.find("no contact law for species (al, al), which can touch"), std::string::npos) << message;
  EXPECT_EQ(message.find("to mix"), std::string::npos) << message;
}

// A lone particle still needs a law with the wall it can touch.
TEST(SceneRules, OneParticleAndAWallNeedTheirLaw) {
  const std::string message =
      refusal("one_particle_wall", kHead + "particles: [{type: particle, species: al, position: [0.02, 0.02, 0.03], "
                                           "radius: 1 mm}]\nwalls: [{type: plane, species: steel, point: [0, 0, 0], "
                                           "normal: [0, 0, 1]}]\n");
  EXPECT_NE(message.find("no contact law for species (al, steel)"), std::string::npos) << message;
  EXPECT_NE(message.find("to mix"), std::string::npos) << "unlike pairs may be mixed: " << message;
}

// The resource guard: 10 x 10 x 10 lattice sites at 1 KiB each need ~1 MB.
TEST(SceneRules, ResourceGuardRefusesAtTheKeyBeforeAllocating) {
  const std::string lattice =
      kHead + "contact_laws: [{normal: {type: linear_spring_dashpot, stiffness: 1000}}]\n"
              "particles:\n"
              "  - {type: lattice, species: al, spacing: 4 mm, radius: 1 mm,\n"
              "     region: {min: [0, 0, 0], max: [0.04, 0.04, 0.04]}}\n";
  EXPECT_EQ(refusal("guard_fits", lattice, {.maxMemoryBytes = 2e6}), "");
  const std::string message = refusal("guard_refuses", lattice, {.maxMemoryBytes = 5e5});
  EXPECT_NE(message.find(":5:43: this insertion (lattice sites) would create 1000 particles"), std::string::npos)
      << message;  // line 6, column of 'spacing'
  EXPECT_NE(message.find("more than the limit --max-memory"), std::string::npos) << message;
}

// Each insertion fits, their sum does not: the error names the last one.
TEST(SceneRules, ResourceGuardAddsTheInsertions) {
  const std::string twoLattices =
      kHead + "contact_laws: [{normal: {type: linear_spring_dashpot, stiffness: 1000}}]\n"
              "particles:\n"
              "  - {type: lattice, species: al, spacing: 4 mm, radius: 1 mm, region: {min: [0, 0, 0], max: [0.04, 0.04, 0.02]}}\n"
              "  - {type: lattice, species: al, spacing: 4 mm, radius: 1 mm, region: {min: [0, 0, 0.02], max: [0.04, 0.04, 0.04]}}\n";
  const std::string message = refusal("guard_sum", twoLattices, {.maxMemoryBytes = 8e5});
  EXPECT_NE(message.find(":6:"), std::string::npos) << message;
  EXPECT_NE(message.find("the insertions together would create 1000 particles"), std::string::npos) << message;
}

// Insertion during the run: rate x duration, unless an outflow removes particles (then the total inserted is
// not what is present at once). 2000 particles/s for 0.1 s = 200 particles, ~200 KiB.
TEST(SceneRules, ResourceGuardIntegratesTheInsertionRate) {
  const std::string pour =
      kHead + "contact_laws: [{normal: {type: linear_spring_dashpot, stiffness: 1000}}]\n"
              "particles: [{type: rate_box, species: al, radius: 1 mm, rate: 2000 * (t < 0.05) * 2,\n"
              "             region: {min: [0, 0, 0.02], max: [0.04, 0.04, 0.04]}}]\n";
  const std::string message = refusal("guard_rate", pour, {.maxMemoryBytes = 1e5});
  EXPECT_NE(message.find("this insertion (rate x duration) would create 200 particles"), std::string::npos) << message;
  EXPECT_EQ(refusal("guard_rate_fits", pour, {.maxMemoryBytes = 3e5}), "");
  // With an outflow, what can be present at once is bounded by the region's capacity as well (random close
  // packing of its smallest particles: 0.64 x 3.2e-5 m^3 / 4.19e-9 m^3 = 4,890 here): a pour of 1e5 particles
  // in all fits 9.5 MiB with an outflow, not without one.
  const std::string outflow = "boundaries: [{type: delete_box, region: {min: [0, 0, 0], max: [0.04, 0.04, 0.01]}}]\n";
  std::string longPour = pour;
  longPour.replace(longPour.find("rate: 2000"), 10, "rate: 1e6 ");
  EXPECT_EQ(refusal("guard_rate_outflow", longPour + outflow, {.maxMemoryBytes = 1e7}), "");
  EXPECT_NE(refusal("guard_rate_no_outflow", longPour, {.maxMemoryBytes = 1e7}).find("rate x duration"), std::string::npos);
  const std::string capacity = refusal("guard_rate_outflow_small", longPour + outflow, {.maxMemoryBytes = 1e6});
  EXPECT_NE(capacity.find("this insertion (the region's capacity) would create 4889.24 particles"), std::string::npos)
      << capacity;
}

TEST(SceneRules, ByteSizesRead) {
  EXPECT_DOUBLE_EQ(*parseByteSize("2GB"), 2e9);
  EXPECT_DOUBLE_EQ(*parseByteSize("512 MiB"), 512.0 * 1024 * 1024);
  EXPECT_DOUBLE_EQ(*parseByteSize("3e9"), 3e9);
  EXPECT_FALSE(parseByteSize("lots"));
  EXPECT_FALSE(parseByteSize("-1GB"));
  EXPECT_FALSE(parseByteSize("1 XB"));
}

// Walls across periodic axes: a closed box inside the period and a prism along the axis are allowed; a wedge
// that opens along the axis is unbounded and crosses it.
TEST(SceneRules, IntersectionWallsAgainstAPeriodicAxis) {
  const std::string scene =
      kHead + "contact_laws: [{normal: {type: linear_spring_dashpot, stiffness: 1000}}]\n"
              "particles: [{type: particle, species: al, position: [0.035, 0.035, 0.035], radius: 1 mm}]\n"
              "boundaries: [{type: periodic, axis: x}]\n";
  auto face = [](const std::string& point, const std::string& normal) {
    return "{point: [" + point + "], normal: [" + normal + "]}";
  };
  const std::string box = "walls: [{type: intersection, species: steel, faces: [" + face("0.01, 0, 0", "-1, 0, 0") +
                          ", " + face("0.02, 0, 0", "1, 0, 0") + ", " + face("0, 0.01, 0", "0, -1, 0") + ", " +
                          face("0, 0.02, 0", "0, 1, 0") + ", " + face("0, 0, 0.01", "0, 0, -1") + ", " +
                          face("0, 0, 0.02", "0, 0, 1") + "]}]\n";
  EXPECT_EQ(refusal("box_in_period", scene + box), "");
  const std::string prism = "walls: [{type: intersection, species: steel, faces: [" + face("0, 0.01, 0", "0, -1, 0") +
                            ", " + face("0, 0.02, 0", "0, 1, 0") + ", " + face("0, 0, 0.01", "0, 0, -1") + ", " +
                            face("0, 0, 0.02", "0, 0, 1") + "]}]\n";
  EXPECT_EQ(refusal("prism_along_axis", scene + prism), "");
  const std::string wedge = "walls: [{type: intersection, species: steel, faces: [" + face("0.02, 0, 0.01", "1, 0, -1") +
                            ", " + face("0.02, 0, 0.01", "-1, 0, -1") + "]}]\n";
  const std::string message = refusal("wedge_across_axis", scene + wedge);
  EXPECT_NE(message.find("walls[0] ('intersection') crosses the periodic axis x"), std::string::npos) << message;
}

// A pair with no law of its own takes the harmonic mean of the two species' laws (springs in series, the case
// reference): kn = 2 x 1000 x 3000 / (1000 + 3000) = 1500 N/m, seen in the duration of an undamped head-on
// collision, pi sqrt(m*/kn) = 1.856e-4 s (1000 N/m would give 2.27e-4 s, 3000 N/m 1.31e-4 s); counted in
// steps of t_c/186, to two steps.
TEST(SceneRules, UnlistedPairMixesTheSpeciesLawsByTheHarmonicMean) {
  RunPlan plan = test::planFromYaml(
      "mixed_law",
      "simulation: {end_time: 1, time_step: 1e-6, domain: {min: [-0.01, -0.01, -0.01], max: [0.01, 0.01, 0.01]}}\n"
      "species: [{name: a, density: 2500}, {name: b, density: 2500}]\n"
      "contact_laws:\n  - {species: [a, a], normal: {type: linear_spring_dashpot, stiffness: 1000}}\n"
      "  - {species: [b, b], normal: {type: linear_spring_dashpot, stiffness: 3000}}\n"
      "particles:\n  - {type: particle, species: a, radius: 0.001, position: [-0.00101, 0, 0], velocity: [0.1, 0, 0]}\n"
      "  - {type: particle, species: b, radius: 0.001, position: [0.00101, 0, 0], velocity: [-0.1, 0, 0]}\n");
  Simulation& s = *plan.simulation;
  const auto& p = s.particles();
  const double m = 2500 * 4.0 / 3.0 * std::numbers::pi * 1e-9, expected = std::numbers::pi * std::sqrt(0.5 * m / 1500);
  long touching = 0;
  while (s.time() < 1e-3) {
    s.step();
    if ((p.position[1] - p.position[0]).norm() < 0.002) ++touching;
  }
  EXPECT_NEAR(static_cast<double>(touching) * 1e-6, expected, 2e-6);
}
