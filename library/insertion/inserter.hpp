#pragma once
// Inserters create particles. The ones here fill the domain before the first step; rate-based
// insertion during the run comes later through the same kind.
#include <memory>

#include "params/params.hpp"
#include "particles/particle_store.hpp"

namespace dpm {

class BuildContext;
class Catalog;

class Inserter {
 public:
  virtual ~Inserter() = default;
  virtual void insert(ParticleStore& particles, BuildContext& context) = 0;
};

void registerInserters(Catalog& catalog);

}  // namespace dpm
