#pragma once
// Regions: parts of space named in a case (box, sphere, cylinder, half-space and their intersection, union and
// complement), one language for every component that fills, empties or (later) measures a part of the scene.
#include <memory>
#include <optional>
#include <random>
#include <string>

#include "core/box.hpp"
#include "core/location.hpp"

namespace dpm {

class BuildContext;
class Catalog;
class Params;

// A region's volume: analytic, or a Monte Carlo estimate with its binomial standard error.
struct RegionVolume {
  double value = 0;
  double standardError = 0;  // 0 for an analytic volume
  long long samples = 0;     // Monte Carlo samples drawn; 0 for an analytic volume
  bool exact() const { return samples == 0; }
};

class Region {
 public:
  virtual ~Region() = default;

  virtual bool contains(const Vec3& x) const = 0;
  // Negative inside, positive outside, and never larger in magnitude than the distance to the region's surface
  // (exact for box, sphere and half-space; a bound for the others), so that signedDistance(x) <= -r proves
  // that a sphere of radius r centred at x lies wholly inside.
  virtual double signedDistance(const Vec3& x) const = 0;
  // An axis-aligned box holding the region; for the unbounded kinds (half-space, complement), within the domain.
  virtual Box bounds() const = 0;
  // The region as a plain box, when it is one: inserters then keep their own sampling (and results) of a box.
  virtual std::optional<Box> asBox() const { return std::nullopt; }

  // Analytic where the kind has a formula, else a Monte Carlo estimate in the bounds; computed once.
  const RegionVolume& volume() const;
  // The share of the bounds the region fills: the acceptance rate of rejection sampling.
  double fractionOfBounds() const;
  // A uniformly distributed point inside (rejection from the bounds). Throws a CaseError, naming the region's
  // key, when the region fills too little of its bounds for rejection to find points in reasonable time.
  Vec3 sample(std::mt19937_64& rng) const;

  const SourceLocation& where() const { return where_; }

  // Samples of the Monte Carlo volume; the estimate's relative error is about sqrt((1 - f) / (f n)) for a
  // region filling a share f of its bounds (1e-3 for half of them).
  static constexpr long long kVolumeSamples = 1'000'000;
  // Below this share of its bounds a region is refused for sampling: a rejection loop would take too long.
  static constexpr double kSmallestFraction = 1e-4;

 protected:
  explicit Region(SourceLocation where) : where_(std::move(where)) {}
  // The analytic volume, where the kind has one.
  virtual std::optional<RegionVolume> analyticVolume() const { return std::nullopt; }
  // The Monte Carlo estimate in `within` (the bounds unless a kind knows a smaller box), with a fixed seed:
  // the same case gives the same volume on every run.
  RegionVolume monteCarloVolume(const Box& within) const;

 private:
  SourceLocation where_;
  mutable std::optional<RegionVolume> volume_;
};

// Builds the region of a validated `region` component (kind "region").
std::unique_ptr<Region> makeRegion(const Params& p, BuildContext& context);

void registerRegions(Catalog& catalog);

}  // namespace dpm
