#pragma once
// What the measurement types share (measurements.cpp, contact_measurements.cpp, flow_measurements.cpp): the
// selection of particles by species and region, and the keys every measurement declares.
#include <algorithm>
#include <memory>
#include <vector>

#include "engine/build_context.hpp"
#include "engine/simulation.hpp"
#include "params/spec.hpp"
#include "regions/region.hpp"

namespace dpm {

class Catalog;

// Which particles a measurement counts: by species (all if none are named) and, optionally, inside a region.
class Selection {
 public:
  Selection(const Params& p, BuildContext& context) {
    if (p.has("species"))
      for (const auto& name : p.strings("species")) species_.push_back(context.species.index(name));
    if (p.has("region")) region_ = makeRegion(p.section("region"), context);
  }
  bool ofSpecies(int species) const {
    return species_.empty() || std::find(species_.begin(), species_.end(), species) != species_.end();
  }
  // Whether x is in the region (true without one).
  bool inRegion(const Vec3& x) const { return !region_ || region_->contains(x); }
  // The free particles of the species whose centre is in the region.
  template <class Visit>
  void forEach(const Simulation& s, Visit&& visit) const {
    const auto& p = s.particles();
    for (std::size_t i = 0; i < p.mobile(); ++i)
      if (ofSpecies(p.species[i]) && inRegion(p.position[i])) visit(i);
  }

 private:
  std::vector<int> species_;
  std::unique_ptr<const Region> region_;
};

inline int axisOf(const Params& p, const std::string& key = "component") { return p.string(key)[0] - 'x'; }

void declareSelection(Spec& s);
void declareName(Spec& s);
void declareComponent(Spec& s);

// The measurements of the other files, registered by registerMeasurements.
void registerContactMeasurements(Catalog& catalog);  // elastic_energy, stress
void registerFlowMeasurements(Catalog& catalog);     // mass_flux, front_position

}  // namespace dpm
