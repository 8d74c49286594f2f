#pragma once
// Where the random inserters put a particle: a uniformly random centre such that the whole sphere lies inside
// the insertion region.
#include <optional>
#include <random>

#include "boundaries/boundary.hpp"
#include "core/box.hpp"
#include "regions/region.hpp"

namespace dpm {

class CentreSampler {
 public:
  // For a region other than a box, finds out once (with a fixed seed) how often a random point of the region's
  // bounds has room for a particle of `largestRadius`, which sets the trial limit; throws a CaseError naming
  // the region when none of kProbes has.
  CentreSampler(const Region& region, const Topology& topology, double largestRadius);

  // A box draws three uniform numbers, as inserters always did (the same particles as before regions); across
  // a periodic face the sphere may straddle it. Any other region: rejection from its bounds, shrunk by r, until
  // the region's signed distance proves the sphere inside; nullopt (counted as a failed attempt by the caller)
  // only if the trial limit is reached, which for the largest particles has a probability of exp(-200).
  std::optional<Vec3> draw(double r, std::mt19937_64& rng) const;

  static constexpr long long kProbes = 100'000;

 private:
  const Region& region_;
  std::optional<Box> box_;
  Box bounds_;
  Topology topology_;
  long long mostTrials_ = 0;
};

}  // namespace dpm
