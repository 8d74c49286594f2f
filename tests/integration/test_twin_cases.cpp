// A YAML case and its XML twin are one tree: they must give the same run, bit for bit.
#include <gtest/gtest.h>

#include "case_helpers.hpp"

using namespace dpm;

TEST(TwinCases, SettlingYamlAndXmlGiveIdenticalState) {
  const auto dir = test::sourceDir() / "cases";
  RunPlan yaml = buildRun(loadCase((dir / "settling.yaml").string()));
  RunPlan xml = buildRun(loadCase((dir / "settling.xml").string()));
  for (int i = 0; i < 15000; ++i) {  // 0.05 s: the first particles reach the floor and each other
    yaml.simulation->step();
    xml.simulation->step();
  }
  const ParticleStore& a = yaml.simulation->particles();
  const ParticleStore& b = xml.simulation->particles();
  ASSERT_EQ(a.owned(), b.owned());
  ASSERT_GT(a.owned(), 0u);
  ASSERT_GT(yaml.simulation->contactCount(), 0u) << "the test must exercise contacts";
  for (std::size_t i = 0; i < a.owned(); ++i) {
    ASSERT_EQ(a.id[i], b.id[i]);
    ASSERT_EQ(a.position[i], b.position[i]) << "particle " << a.id[i];
    ASSERT_EQ(a.velocity[i], b.velocity[i]) << "particle " << a.id[i];
    ASSERT_EQ(a.angularVelocity[i], b.angularVelocity[i]) << "particle " << a.id[i];
    ASSERT_EQ(a.radius[i], b.radius[i]);
  }
}
