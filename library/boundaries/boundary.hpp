#pragma once
// Boundaries change what happens at the edges of the domain. Periodic boundaries only mark an axis
// periodic (the engine then wraps positions and makes ghost images across it); others act on the
// particles once per step (deletion).
#include <array>
#include <cstddef>

namespace dpm {

class Catalog;

struct Topology {
  std::array<bool, 3> periodic{false, false, false};
};

class BinaryReader;
class BinaryWriter;
class ParticleStore;

class Boundary {
 public:
  virtual ~Boundary() = default;
  virtual void configure(Topology&) const {}
  // Called once per step after the drift (ghosts may be present: removing drops them). Returns how many it removed.
  virtual bool actsDuringRun() const { return false; }
  virtual std::size_t duringRun(ParticleStore&, double /*t*/) { return 0; }
  // Checkpoints: what a run-time boundary remembers between steps (none of today's do).
  virtual void saveState(BinaryWriter&) const {}
  virtual void restoreState(BinaryReader&) {}
};

void registerBoundaries(Catalog& catalog);

}  // namespace dpm
