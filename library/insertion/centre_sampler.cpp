#include "insertion/centre_sampler.hpp"

#include <cmath>

#include "core/diagnostics.hpp"
#include "core/text.hpp"

namespace dpm {
namespace {

// A uniformly random centre for a sphere of radius r inside the box (wholly, except across periodic faces).
Vec3 randomCentreInBox(const Box& region, double r, const Topology& topology, std::mt19937_64& rng) {
  Vec3 x;
  for (int a = 0; a < 3; ++a) {
    const bool periodic = topology.periodic[static_cast<std::size_t>(a)];
    const double lo = region.min[a] + (periodic ? 0 : r), hi = region.max[a] - (periodic ? 0 : r);
    x[a] = lo < hi ? std::uniform_real_distribution<double>(lo, hi)(rng) : 0.5 * (lo + hi);
  }
  return x;
}

// One trial for a region of any shape: a point of its bounds shrunk by r, if the sphere there is inside.
std::optional<Vec3> trial(const Region& region, const Box& shrunk, double r, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const double a = u(rng), b = u(rng), c = u(rng);
  const Vec3 x = shrunk.min + Vec3(a, b, c).cwiseProduct(shrunk.size());
  if (region.signedDistance(x) <= -r) return x;
  return std::nullopt;
}

Box shrink(const Box& b, double r) { return {(b.min.array() + r).matrix(), (b.max.array() - r).matrix()}; }
bool isEmpty(const Box& b) { return (b.max.array() < b.min.array()).any(); }

}  // namespace

CentreSampler::CentreSampler(const Region& region, const Topology& topology, double largestRadius)
    : region_(region), box_(region.asBox()), bounds_(region.bounds()), topology_(topology) {
  if (box_) return;
  const Box shrunk = shrink(bounds_, largestRadius);
  long long room = 0;
  if (!isEmpty(shrunk)) {
    std::mt19937_64 rng(0xc0ffee);  // fixed: the probe does not touch the case's random stream
    for (long long k = 0; k < kProbes; ++k)
      if (trial(region, shrunk, largestRadius, rng)) ++room;
  }
  if (room == 0)
    throw CaseError(region.where(), "no particle of radius " + formatNumber(largestRadius) +
                                        " m fits wholly inside the region: none of " + std::to_string(kProbes) +
                                        " random points of its bounding box has room for one; use smaller "
                                        "particles or a larger region");
  mostTrials_ = static_cast<long long>(std::ceil(200.0 * kProbes / static_cast<double>(room)));
}

std::optional<Vec3> CentreSampler::draw(double r, std::mt19937_64& rng) const {
  if (box_) return randomCentreInBox(*box_, r, topology_, rng);
  const Box shrunk = shrink(bounds_, r);
  if (isEmpty(shrunk)) return std::nullopt;
  for (long long k = 0; k < mostTrials_; ++k)
    if (const auto x = trial(region_, shrunk, r, rng)) return x;
  return std::nullopt;
}

}  // namespace dpm
