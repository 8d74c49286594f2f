#pragma once
// Particle size distributions (of the radius), a registry kind of their own so that every inserter
// offers the same choice.
#include <random>

namespace dpm {

class Catalog;

class SizeDistribution {
 public:
  virtual ~SizeDistribution() = default;
  virtual double sample(std::mt19937_64& rng) const = 0;
  virtual double largest() const = 0;
  virtual double smallest() const = 0;
  // E[r^3]: the mean particle volume over 4 pi / 3, which turns volume fractions of a mixture into number ones.
  virtual double meanRadiusCubed() const = 0;
};

void registerSizeDistributions(Catalog& catalog);

}  // namespace dpm
