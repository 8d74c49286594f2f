#pragma once
// Outputs write results while the run goes, each on its own trigger, into the run's folder.
// Every output can be checkpointed: it saves what it needs to continue its files (counters, the entries
// of its series, the length of what it has written), and `resume` reopens them after a restart so that
// a series lists every snapshot once, in time order, with nothing written after the checkpoint left over.
#include <filesystem>
#include <string>
#include <vector>

namespace dpm {

class BinaryReader;
class BinaryWriter;
class Catalog;
class Simulation;

class Output {
 public:
  virtual ~Output() = default;
  // A fresh run: creates the output's files in `folder`.
  virtual void open(const std::filesystem::path& folder) = 0;
  virtual bool due(const Simulation& simulation) = 0;
  virtual void write(const Simulation& simulation) = 0;
  // The files it writes in the run folder ('*' for a snapshot number), so that two outputs never share one.
  virtual std::vector<std::string> fileNames() const = 0;
  // Called once after the last step, after write() was offered the final state (engine/run_loop.cpp
  // closeOutputs: unless an event disabled the output); returns the files a user should open, for the summary.
  virtual std::vector<std::filesystem::path> close(const Simulation& simulation) = 0;

  // Whether the forces of the step that ends at (time, step) must be recorded as contacts for this
  // output (contact network, coordination). `last` is true for the run's last step, whose state is written after it (closeOutputs).
  virtual bool needsContacts(double /*time*/, long /*step*/, double /*dt*/, bool /*last*/) const { return false; }

  // Checkpoint and restart: saveState() is called right after the outputs of a step were written;
  // resume() replaces open() when a run continues from that checkpoint, in the same folder. resume()
  // throws FormatError on a state no output writes and RunError when a file it continues is missing.
  virtual void saveState(BinaryWriter& out) const = 0;
  virtual void resume(const std::filesystem::path& folder, BinaryReader& state) = 0;
};

void registerOutputs(Catalog& catalog);     // vtk
void registerCsvOutputs(Catalog& catalog);  // particle_trace, energy_series
void registerHdf5Output(Catalog& catalog);  // hdf5

}  // namespace dpm
