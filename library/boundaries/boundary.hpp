#pragma once
// Boundaries change what happens at the edges of the domain. Periodic boundaries only mark an axis
// periodic; the engine then wraps positions and makes ghost images across it.
#include <array>

namespace dpm {

class Catalog;

struct Topology {
  std::array<bool, 3> periodic{false, false, false};
};

class Boundary {
 public:
  virtual ~Boundary() = default;
  virtual void configure(Topology& topology) const = 0;
};

void registerBoundaries(Catalog& catalog);

}  // namespace dpm
