#pragma once
// Inserters create particles: before the first step (insert), during the run (duringRun), or both.
#include <memory>
#include <random>
#include <vector>

#include "params/params.hpp"
#include "particles/particle_store.hpp"

namespace dpm {

class BinaryReader;
class BinaryWriter;
class BuildContext;
class Catalog;

class Inserter {
 public:
  virtual ~Inserter() = default;
  // Before the first step.
  virtual void insert(ParticleStore& particles, BuildContext& context) = 0;
  // During the run: called once per step, after the drift (ghosts may be present: adding drops them), for the step
  // from t to t + dt. Returns how many particles it added.
  virtual bool actsDuringRun() const { return false; }
  virtual std::size_t duringRun(ParticleStore&, double /*t*/, double /*dt*/, std::mt19937_64&) { return 0; }
  // What it may add during the run: sizes the neighbour search, the time step and the contact laws needed.
  virtual double largestRadius() const { return 0; }
  virtual double smallestRadius() const { return 0; }
  virtual std::vector<int> runTimeSpecies() const { return {}; }
  // Checkpoints: what a run-time inserter remembers between steps.
  virtual void saveState(BinaryWriter&) const {}
  virtual void restoreState(BinaryReader&) {}
};

void registerInserters(Catalog& catalog);

}  // namespace dpm
