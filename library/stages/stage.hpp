#pragma once
// Analysis stages run after the simulation, in the order the case lists them. Coarse-graining and
// tracking arrive as further stage types.
#include <filesystem>
#include <string>
#include <vector>

namespace dpm {

class Catalog;
class Output;
class Simulation;

class Stage {
 public:
  virtual ~Stage() = default;
  // The files it writes in the run folder, so that no output or other stage writes them too.
  virtual std::vector<std::string> fileNames() const = 0;
  // Returns the files it wrote.
  virtual std::vector<std::filesystem::path> run(const Simulation& simulation, const std::filesystem::path& folder) = 0;
  // A stage that samples the running simulation (coarse-graining) is also an output: the run loop drives it
  // like one (schedule, contacts, checkpoint, close), whatever events do to the case's outputs.
  virtual Output* duringRun() { return nullptr; }
};

void registerStages(Catalog& catalog);
void registerCgStage(Catalog& catalog);  // cg/cg_stage.cpp

}  // namespace dpm
