#pragma once
// Which species and radius each inserted particle has: one species or a mixture of several, by number or by
// volume fraction, with one size distribution for all of them or one per species.
#include <memory>
#include <random>
#include <vector>

#include "insertion/size_distribution.hpp"
#include "params/params.hpp"
#include "params/spec.hpp"

namespace dpm {

class BuildContext;

class Mixture {
 public:
  // The keys species, fractions, fractions_by, radius and radii.
  static void declare(Spec& s);
  Mixture(const Params& p, BuildContext& context);

  // For one size distribution shared by every species, the order of the two draws is each inserter's own from
  // before (its particles stay the same); with one per species, the species is drawn first.
  enum class Order { RadiusFirst, SpeciesFirst };
  struct Drawn {
    std::size_t kind;  // an index into the mixture's species
    double radius;
  };
  Drawn draw(std::mt19937_64& rng, Order order) const;

  std::size_t kinds() const { return species_.size(); }
  int species(std::size_t kind) const { return species_[kind]; }
  double density(std::size_t kind) const { return densities_[kind]; }
  const std::vector<int>& allSpecies() const { return species_; }
  double largestRadius() const;
  double smallestRadius() const;
  double largestDensity() const;
  // The number fraction of each species that the draws follow (the volume fractions turned into number ones).
  const std::vector<double>& numberFractions() const { return numberFractions_; }

 private:
  const SizeDistribution& sizes(std::size_t kind) const { return *radii_[radii_.size() == 1 ? 0 : kind]; }
  std::size_t pickKind(std::mt19937_64& rng) const;

  std::vector<int> species_;
  std::vector<double> densities_;  // of each species above
  std::vector<std::unique_ptr<SizeDistribution>> radii_;  // one for all species, or one per species
  std::vector<double> numberFractions_;
  mutable std::discrete_distribution<int> pick_;  // drawing changes its state, not the mixture
};

}  // namespace dpm
