#pragma once
// Inserters create particles: before the first step (insert), during the run (duringRun), or both.
#include <memory>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "params/params.hpp"
#include "particles/particle_store.hpp"

namespace dpm {

class BinaryReader;
class BinaryWriter;
class BuildContext;
class Catalog;

// How many particles an insertion will create, estimated from its keys before anything is allocated, for the
// resource guard (engine/resource_guard.hpp).
struct PlannedParticles {
  double count = 0;       // an estimate from above; may be huge or infinite for a case that asks too much
  SourceLocation where;   // the key that sets it
  std::string basis;      // how it was estimated, for the message ("lattice sites", "rate x duration")
  // For run-time insertion with an outflow (which removes particles, so `count` is not what is present at once):
  // the most present at once, and how it was estimated (a region's capacity). None: no bound is known.
  std::optional<double> atOnce;
  std::string atOnceBasis;
};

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
  // What insert() (or, for a run-time inserter, the whole run) will create.
  virtual PlannedParticles planned() const = 0;
  // Checkpoints: what a run-time inserter remembers between steps.
  virtual void saveState(BinaryWriter&) const {}
  virtual void restoreState(BinaryReader&) {}
};

void registerInserters(Catalog& catalog);

}  // namespace dpm
