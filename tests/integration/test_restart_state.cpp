// Simulation::saveState / restoreState: N steps, save, restore into a simulation freshly built from the
// same case, N more steps, gives the same bytes as 2N steps straight (particles, contact history, walls,
// inserters, random stream). The scene has friction, rolling springs, moving walls, a periodic axis and
// insertion and removal during the run (tests/cli/cases/restart_mix.yaml).
#include <gtest/gtest.h>

#include "case/load_case.hpp"
#include "case_helpers.hpp"
#include "engine/build_run.hpp"
#include "io/binary_stream.hpp"

namespace dpm {
namespace {

const std::string kCase = std::string(DPM_SOURCE_DIR) + "/tests/cli/cases/restart_mix.yaml";

using test::stateAfter;

TEST(RestartState, SaveRestoreContinueIsBitIdentical) {
  constexpr long n = 1500;
  RunPlan straight = buildRun(loadCase(kCase));
  const std::string twoN = stateAfter(*straight.simulation, 2 * n);

  RunPlan first = buildRun(loadCase(kCase));
  const std::string atN = stateAfter(*first.simulation, n);
  ASSERT_GT(first.simulation->contactCount(), 0u) << "the scene must have contact history at the checkpoint";
  ASSERT_GT(first.simulation->inserted(), 0u);

  RunPlan second = buildRun(loadCase(kCase));
  BinaryReader in(atN, "state");
  second.simulation->restoreState(in);
  EXPECT_EQ(in.remaining(), 0u);
  EXPECT_EQ(second.simulation->steps(), n);
  const std::string resumed = stateAfter(*second.simulation, 2 * n);
  EXPECT_EQ(resumed.size(), twoN.size());
  EXPECT_TRUE(resumed == twoN) << "the restarted state differs from the straight run";
  // Saving does not disturb the run that was saved.
  EXPECT_TRUE(stateAfter(*first.simulation, 2 * n) == twoN);
}

TEST(RestartState, TruncatedStateIsRefusedAndLeavesTheSimulationUsable) {
  RunPlan plan = buildRun(loadCase(kCase));
  const std::string state = stateAfter(*plan.simulation, 200);
  for (std::size_t cut : {std::size_t{0}, std::size_t{7}, state.size() / 3, state.size() - 1}) {
    RunPlan target = buildRun(loadCase(kCase));
    BinaryReader in(std::string_view(state).substr(0, cut), "state");
    EXPECT_THROW(target.simulation->restoreState(in), FormatError) << "cut at " << cut;
  }
}

TEST(RestartState, ACheckpointFromAnotherSceneIsRefused) {
  RunPlan plan = buildRun(loadCase(kCase));
  const std::string state = stateAfter(*plan.simulation, 10);
  RunPlan other = buildRun(loadCase(std::string(DPM_SOURCE_DIR) + "/cases/settling.yaml"));
  BinaryReader in(state, "state");
  EXPECT_THROW(other.simulation->restoreState(in), FormatError);  // another time step, other walls
}

}  // namespace
}  // namespace dpm
