// Benchmark B1 (bench/BENCH.md) as a physics cross-check: after 10,000 steps the kinetic
// energy ratio is 0.171 for both MercuryDPM and LIGGGHTS, "within a few percent whatever its random seed".
// The figure is the translational kinetic energy (rotation starts at zero and ends with about 44% of the
// translational energy, so the total-energy ratio is about 0.30; only the translational ratio matches both codes).
#include <gtest/gtest.h>

#include "case_helpers.hpp"

using namespace dpm;

TEST(BenchB1, CoolingGasMatchesTheReferenceEnergyRatio) {
  RunPlan plan = buildRun(loadCase((test::sourceDir() / "cases/bench_b1.yaml").string()));
  Simulation& s = *plan.simulation;
  ASSERT_EQ(s.particles().owned(), 8000u);
  ASSERT_DOUBLE_EQ(s.settings().timeStep, 1e-6);
  const double before = s.kineticEnergy();
  ASSERT_EQ(s.rotationalEnergy(), 0);
  for (int i = 0; i < 10000; ++i) s.step();
  // 3%: the spread the reference allows between seeds and codes ("within a few percent").
  EXPECT_NEAR(s.translationalEnergy() / before, 0.171, 0.03 * 0.171);
}
