#pragma once
// Outputs write results while the run goes, each on its own trigger, into the run's folder.
#include <filesystem>
#include <string>
#include <vector>

namespace dpm {

class Catalog;
class Simulation;

class Output {
 public:
  virtual ~Output() = default;
  virtual void open(const std::filesystem::path& folder) = 0;
  virtual bool due(const Simulation& simulation) = 0;
  virtual void write(const Simulation& simulation) = 0;
  // Called once after the last step; returns the files a user should open, for the summary.
  virtual std::vector<std::filesystem::path> close(const Simulation& simulation) = 0;
};

void registerOutputs(Catalog& catalog);     // vtk
void registerCsvOutputs(Catalog& catalog);  // particle_trace, energy_series

}  // namespace dpm
