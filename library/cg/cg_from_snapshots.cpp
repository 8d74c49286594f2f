#include "cg/cg_from_snapshots.hpp"

#include <chrono>

#include "cg/cg_snapshot_reader.hpp"
#include "cg/cg_stage.hpp"
#include "core/diagnostics.hpp"
#include "core/text.hpp"
#include "engine/simulation.hpp"

namespace dpm {

CgFromSnapshotsReport runCgOnSnapshots(RunPlan& plan, const std::filesystem::path& snapshotFile,
                                       const std::filesystem::path& folder) {
  std::vector<std::string> species;
  for (int k = 0; k < plan.simulation->species().size(); ++k) species.push_back(plan.simulation->species()[k].name);
  const CgSnapshotReader reader(snapshotFile, species);
  CgFromSnapshotsReport report;
  report.snapshots = reader.times().size();
  for (auto& stage : plan.stages) {
    auto* cg = dynamic_cast<CgStage*>(stage.get());
    if (!cg) continue;
    ++report.stages;
    CgAccumulator& acc = cg->accumulator();
    CgFromSnapshotsReport::Stage timing{acc.settings().file};
    using Clock = std::chrono::steady_clock;
    const auto seconds = [](Clock::time_point from) { return std::chrono::duration<double>(Clock::now() - from).count(); };
    cg->writers().open(folder);
    for (std::uint64_t k = 0; k < reader.times().size(); ++k) {
      if (!acc.wants(reader.times()[k])) continue;
      if (acc.needsContacts() && !reader.hasContacts(k))
        throw RunError(acc.settings().fieldsWhere.str() + ": these fields need the contacts, and snapshot " +
                       std::to_string(k) + " of '" + snapshotFile.string() + "' has none (its run's hdf5 output had "
                       "contacts: false); drop the contact fields (stress, contact_stress, interaction_force, fabric, "
                       "pressure, ...) or rerun with contacts");
      auto began = Clock::now();
      const CgSnapshot snapshot = reader.read(k, acc.needsContacts());
      timing.readSeconds += seconds(began);
      began = Clock::now();
      const std::vector<CgFrame> frames = acc.add(snapshot);
      timing.sumSeconds += seconds(began);
      began = Clock::now();
      cg->writeFrames(frames);
      timing.writeSeconds += seconds(began);
      ++timing.samples;
    }
    const auto began = Clock::now();
    cg->finish();
    timing.writeSeconds += seconds(began);
    timing.frames = acc.framesDone();
    report.perStage.push_back(timing);
    for (auto& f : cg->writers().files()) report.files.push_back(f);
  }
  if (report.stages == 0)
    throw RunError("the case has no stage of type 'cg': nothing to coarse-grain (add one under 'stages')");
  return report;
}

}  // namespace dpm
