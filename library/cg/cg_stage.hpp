#pragma once
// Stage 'cg': coarse-graining declared in the case. During the run it samples the simulation on its schedule
// (an Output the run loop drives, checkpointed with the run); `dpmapp cg case --from RUN` feeds the same
// accumulator the snapshots of RUN's hdf5 output instead (cg_from_snapshots.hpp).
#include <memory>

#include "cg/cg_accumulator.hpp"
#include "cg/cg_writers.hpp"
#include "io/output.hpp"
#include "io/snapshot_schedule.hpp"
#include "stages/stage.hpp"

namespace dpm {

class CgStage final : public Stage, public Output {
 public:
  CgStage(const Params& p, CgSettings settings, double endTime);

  // Stage: its frames are written while the run goes and at close(); nothing is left for after the run.
  std::vector<std::string> fileNames() const override { return writers_.fileNames(); }
  std::vector<std::filesystem::path> run(const Simulation&, const std::filesystem::path&) override { return {}; }
  Output* duringRun() override { return this; }

  // Output
  void open(const std::filesystem::path& folder) override { writers_.open(folder); }
  bool due(const Simulation& s) override { return schedule_.due(s); }
  void write(const Simulation& s) override;
  std::vector<std::filesystem::path> close(const Simulation& s) override;
  bool needsContacts(double time, long step, double dt, bool last) const override;
  void saveState(BinaryWriter& out) const override;
  void resume(const std::filesystem::path& folder, BinaryReader& state) override;

  // For `dpmapp cg --from`: the same stage on snapshots, written into `folder`.
  CgAccumulator& accumulator() { return accumulator_; }
  CgWriters& writers() { return writers_; }
  void writeFrames(const std::vector<CgFrame>& frames);
  // After the last sample: the frames still open, then what is written at the end (the plots).
  void finish();

 private:
  SnapshotSchedule schedule_;
  CgAccumulator accumulator_;
  CgWriters writers_;
};

}  // namespace dpm
