#pragma once
// Steps a plan and writes its outputs the way engine/run_loop.cpp does (contacts recorded for the force
// computations whose results an output writes), but in pieces, so that tests can stop after any step,
// save the outputs' state, pretend to be killed, and resume them in a new run.
#include <filesystem>
#include <string>
#include <vector>

#include "engine/build_run.hpp"
#include "engine/run_loop.hpp"
#include "io/binary_stream.hpp"

namespace dpm::test {

class OutputDriver {
 public:
  // `lastStep`: the step at which the run would end (finish() writes it; outputs prepare contacts for it).
  OutputDriver(RunPlan& plan, long lastStep) : plan_(plan), sim_(*plan.simulation), lastStep_(lastStep) {}

  // A fresh run: open every output and write the initial state where due.
  void start(const std::filesystem::path& folder) {
    for (auto& out : plan_.outputs) out->open(folder);
    prepare(sim_.time(), sim_.steps());
    sim_.ensureForces();
    writeDue();
  }
  // A restarted run: the simulation must be at the checkpoint's step; states[k] is output k's saveState.
  void resume(const std::filesystem::path& folder, const std::vector<std::string>& states) {
    for (std::size_t k = 0; k < plan_.outputs.size(); ++k) {
      BinaryReader in(states[k], "test state");
      plan_.outputs[k]->resume(folder, in);
    }
  }
  void stepTo(long step) {
    const double dt = sim_.settings().timeStep;
    while (sim_.steps() < step) {
      prepare(sim_.time() + dt, sim_.steps() + 1);
      sim_.step();
      writeDue();
    }
  }
  std::vector<std::string> saveStates() const {
    std::vector<std::string> states;
    for (const auto& out : plan_.outputs) {
      BinaryWriter w;
      out->saveState(w);
      states.push_back(w.bytes());
    }
    return states;
  }
  std::vector<std::filesystem::path> finish() { return closeOutputs(plan_); }

 private:
  void prepare(double time, long step) {
    bool needed = false;
    for (auto& out : plan_.outputs)
      needed = needed || out->needsContacts(time, step, sim_.settings().timeStep, step >= lastStep_);
    sim_.recordContacts(needed);
  }
  void writeDue() { writeDueOutputs(plan_); }

  RunPlan& plan_;
  Simulation& sim_;
  long lastStep_;
};

}  // namespace dpm::test
