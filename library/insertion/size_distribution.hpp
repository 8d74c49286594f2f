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
};

void registerSizeDistributions(Catalog& catalog);

}  // namespace dpm
