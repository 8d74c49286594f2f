// Output 'vtk': particles as points with a vertex cell each (.vtu), walls as surfaces (.vtp), optionally
// the contact network as lines (.vtp), and a .pvd time series of each, for ParaView.
#include <vtkXMLPolyDataWriter.h>
#include <vtkXMLUnstructuredGridWriter.h>

#include <array>
#include <optional>

#include "core/diagnostics.hpp"
#include "engine/build_context.hpp"
#include "engine/simulation.hpp"
#include "io/atomic_file.hpp"
#include "io/binary_stream.hpp"
#include "io/output.hpp"
#include "io/pvd_series.hpp"
#include "io/snapshot_files.hpp"
#include "io/snapshot_schedule.hpp"
#include "io/vtk_datasets.hpp"
#include "io/vtk_write.hpp"
#include "registry/factory.hpp"

namespace dpm {
namespace {

constexpr std::uint32_t kStateVersion = 1;

// One kind of snapshot file and its .pvd: "particles" -> particles_000000.vtu ... and particles.pvd.
struct Series {
  std::string prefix, extension;
  bool enabled;
  std::optional<PvdSeries> pvd;
};

class VtkOutput final : public Output {
 public:
  VtkOutput(const Params& p, double endTime)
      : schedule_(p, {.interval = endTime / 100}),
        particles_{"particles", "vtu", p.boolean("particles"), {}},
        walls_{"walls", "vtp", p.boolean("walls"), {}},
        contacts_{"contacts", "vtp", p.boolean("contacts"), {}} {}

  std::vector<std::string> fileNames() const override {
    std::vector<std::string> names;
    for (const Series* s : all())
      if (s->enabled) names.insert(names.end(), {s->prefix + ".pvd", s->prefix + "_*." + s->extension});
    return names;
  }
  void open(const std::filesystem::path& folder) override {
    folder_ = folder;
    for (Series* s : all())
      if (s->enabled) s->pvd.emplace(folder / (s->prefix + ".pvd"));
  }
  bool due(const Simulation& s) override { return schedule_.due(s); }
  bool needsContacts(double time, long step, double dt, bool last) const override {
    // Coordination numbers are a particle array, so particle files need the contacts as well.
    return (particles_.enabled || contacts_.enabled) && (last || schedule_.wouldBeDue(time, step, dt));
  }
  void write(const Simulation& s) override {
    if (!schedule_.claim(s.steps())) return;
    const auto& p = s.particles();
    if (particles_.enabled)
      add(particles_, s.time(), [&](const auto& file) {
        writeVtk<vtkXMLUnstructuredGridWriter>(file, particleGrid(p, coordinationNumbers(p, s.contactRecords())));
      });
    if (walls_.enabled && !s.walls().empty())
      add(walls_, s.time(), [&](const auto& file) { writeVtk<vtkXMLPolyDataWriter>(file, wallSurfaces(s)); });
    if (contacts_.enabled)
      add(contacts_, s.time(), [&](const auto& file) {
        writeVtk<vtkXMLPolyDataWriter>(file, contactNetwork(p, s.contactRecords()));
      });
    ++count_;
  }
  std::vector<std::filesystem::path> close(const Simulation&) override {
    std::vector<std::filesystem::path> files;
    for (Series* series : all())
      if (series->pvd && series->pvd->size()) files.push_back(series->pvd->file());
    return files;
  }

  void saveState(BinaryWriter& out) const override {
    BinaryWriter state;
    state.put<std::uint32_t>(kStateVersion);
    schedule_.saveState(state);
    state.put<std::uint64_t>(count_);
    for (const Series* s : all()) {
      state.put<std::uint8_t>(s->enabled);
      if (s->enabled) s->pvd->saveState(state);
    }
    out.putSection("vtk", state);
  }

  void resume(const std::filesystem::path& folder, BinaryReader& in) override {
    BinaryReader state = in.section("vtk");
    state.expectVersion(kStateVersion, "vtk output");
    schedule_.resume(state);
    count_ = state.getCount(kMaxSnapshots, "vtk snapshots");
    std::array<std::optional<std::vector<PvdSeries::Entry>>, 3> saved;  // per series, if it was written
    for (auto& entries : saved) {
      if (!state.getBool()) continue;
      entries = PvdSeries::readState(state);
      if (entries->size() > count_) state.fail("a series lists more snapshots than were written");
    }
    state.expectEnd();
    // Everything is read and checked; only now touch the folder.
    if (!std::filesystem::is_directory(folder))
      throw RunError("cannot continue the vtk output: the run folder '" + folder.string() + "' is missing");
    folder_ = folder;
    for (std::size_t k = 0; k < saved.size(); ++k) {
      Series& s = *all()[k];
      const auto pvd = folder / (s.prefix + ".pvd");
      if (saved[k] && s.enabled) requireSeriesFiles(pvd, *saved[k]);
      removeSnapshotsFrom(folder, s.prefix, s.extension, count_);
      // A restart may switch a series on or off (the case's outputs may change): one switched off keeps
      // what it had at the checkpoint, one switched on starts with the next snapshot.
      PvdSeries series(pvd);
      if (saved[k]) series.restore(std::move(*saved[k]));
      if (s.enabled) s.pvd.emplace(std::move(series));
    }
  }

 private:
  std::array<Series*, 3> all() { return {&particles_, &walls_, &contacts_}; }
  std::array<const Series*, 3> all() const { return {&particles_, &walls_, &contacts_}; }

  template <class WriteFile>
  void add(Series& s, double time, WriteFile&& writeFile) {
    const std::string name = snapshotFileName(s.prefix, count_, s.extension);
    writeFile(folder_ / name);
    s.pvd->add(time, name);
  }

  SnapshotSchedule schedule_;
  Series particles_, walls_, contacts_;
  std::filesystem::path folder_;
  std::size_t count_ = 0;  // snapshots written; numbers the next one's files
};

}  // namespace

void registerOutputs(Catalog& catalog) {
  catalog.kind("output", "results written while the simulation runs");
  Spec s("vtk",
         "VTK files for ParaView: particles (.vtu), walls (.vtp), optionally the contact network (.vtp), and a "
         ".pvd time series of each");
  declareScheduleKeys(s, "snapshots", "end_time/100");
  s.boolean("particles", "write particles").byDefault("true");
  s.boolean("walls", "write walls: the part of each inside the domain").byDefault("true");
  s.boolean("contacts", "write the contact network: a line per contact with its forces (contacts_*.vtp, contacts.pvd)")
      .byDefault("false");
  Factory<Output>::add(catalog, "output", std::move(s), [](const Params& p, BuildContext& context) {
    requireOneSchedule(p);
    return std::make_unique<VtkOutput>(p, context.endTime);
  });
}

}  // namespace dpm
