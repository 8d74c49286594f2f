#pragma once
// What a component's factory may read while the simulation is being built.
#include <random>

#include "boundaries/boundary.hpp"
#include "core/box.hpp"
#include "params/params.hpp"
#include "particles/species.hpp"

namespace dpm {

class BuildContext {
 public:
  BuildContext(const SpeciesTable& species, const Box& domain, double endTime, std::mt19937_64& rng)
      : species(species), domain(domain), endTime(endTime), rng(rng) {}

  int speciesIndex(const Params& p, const std::string& key) const { return species.index(p.string(key)); }

  const SpeciesTable& species;
  const Box domain;
  const double endTime;
  std::mt19937_64& rng;
  Topology topology;  // set by the boundaries before anything is inserted
};

}  // namespace dpm
