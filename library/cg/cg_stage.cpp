#include "cg/cg_stage.hpp"

#include "cg/cg_settings.hpp"
#include "engine/build_context.hpp"
#include "engine/simulation.hpp"
#include "io/binary_stream.hpp"
#include "registry/factory.hpp"

namespace dpm {
namespace {

// 2: the accumulator's open frames (mode smoothed has several).
constexpr std::uint32_t kStateVersion = 2;

}  // namespace

CgStage::CgStage(const Params& p, CgSettings settings, double endTime)
    : schedule_(p, {.interval = endTime / 100}),
      accumulator_(std::move(settings)),
      writers_(accumulator_.settings(), accumulator_.grid()) {}

void CgStage::writeFrames(const std::vector<CgFrame>& frames) {
  for (const CgFrame& f : frames) writers_.write(f, *accumulator_.kernel());
}

void CgStage::write(const Simulation& s) {
  if (!accumulator_.wants(s.time()) || !schedule_.claim(s.steps())) return;
  writeFrames(accumulator_.add(snapshotOf(s, accumulator_.needsContacts())));
}

void CgStage::finish() {
  writeFrames(accumulator_.finish());
  writers_.close();
}

std::vector<std::filesystem::path> CgStage::close(const Simulation&) {
  finish();
  return writers_.files();
}

bool CgStage::needsContacts(double time, long step, double dt, bool last) const {
  return accumulator_.needsContacts() && accumulator_.wants(time) && (last || schedule_.wouldBeDue(time, step, dt));
}

void CgStage::saveState(BinaryWriter& out) const {
  BinaryWriter state;
  state.put<std::uint32_t>(kStateVersion);
  schedule_.saveState(state);
  accumulator_.saveState(state);
  writers_.saveState(state);
  out.putSection("cg", state);
}

void CgStage::resume(const std::filesystem::path& folder, BinaryReader& in) {
  BinaryReader state = in.section("cg");
  state.expectVersion(kStateVersion, "cg stage");
  schedule_.resume(state);
  accumulator_.restoreState(state);
  writers_.resume(folder, state, accumulator_.framesDone());
  state.expectEnd();
}

void registerCgStage(Catalog& catalog) {
  Spec s("cg", "coarse-graining: continuum fields (density, velocity, stress, ...) on a grid, from the particles and "
               "contacts, sampled during the run or from an earlier run's hdf5 snapshots (dpmapp cg); "
               "docs/coarse-graining.md");
  declareCgKeys(s);
  Factory<Stage>::add(catalog, "stage", std::move(s), [](const Params& p, BuildContext& c) {
    return std::make_unique<CgStage>(p, readCgSettings(p, c), c.endTime);
  });
}

}  // namespace dpm
