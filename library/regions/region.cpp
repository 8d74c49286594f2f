#include "regions/region.hpp"

#include <cmath>

#include "core/diagnostics.hpp"
#include "core/text.hpp"
#include "engine/build_context.hpp"
#include "registry/factory.hpp"

namespace dpm {

namespace {
Vec3 uniformIn(const Box& b, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const double x = u(rng), y = u(rng), z = u(rng);
  return b.min + Vec3(x, y, z).cwiseProduct(b.size());
}
}  // namespace

const RegionVolume& Region::volume() const {
  if (!volume_) {
    auto analytic = analyticVolume();
    volume_ = analytic ? *analytic : monteCarloVolume(bounds());
  }
  return *volume_;
}

RegionVolume Region::monteCarloVolume(const Box& within) const {
  const double boxVolume = within.size().cwiseMax(0.0).prod();
  if (!(boxVolume > 0)) return {0, 0, kVolumeSamples};
  std::mt19937_64 rng(0x5eed'0f'2e'610e);  // fixed: a case's volume is the same on every run
  long long inside = 0;
  for (long long k = 0; k < kVolumeSamples; ++k)
    if (contains(uniformIn(within, rng))) ++inside;
  const double n = static_cast<double>(kVolumeSamples), p = static_cast<double>(inside) / n;
  // Binomial standard error; with no hit at all, one sample's share, not a misleading zero.
  const double error = inside == 0 ? boxVolume / n : boxVolume * std::sqrt(p * (1 - p) / n);
  return {boxVolume * p, error, kVolumeSamples};
}

double Region::fractionOfBounds() const {
  const double boxVolume = bounds().size().cwiseMax(0.0).prod();
  return boxVolume > 0 ? volume().value / boxVolume : 0.0;
}

Vec3 Region::sample(std::mt19937_64& rng) const {
  const double f = fractionOfBounds();
  if (!(f >= kSmallestFraction))
    throw CaseError(where_, "the region fills " + formatNumber(100 * f) +
                                "% of its bounding box, too little to draw points in it by rejection (at least " +
                                formatNumber(100 * kSmallestFraction) +
                                "%): it is empty or very thin; intersect it with a box close around it");
  const Box b = bounds();
  // 1000 / f trials miss with probability exp(-1000): the limit only makes a broken region fail, not hang.
  const auto most = static_cast<long long>(std::ceil(1000 / f));
  for (long long k = 0; k < most; ++k) {
    const Vec3 x = uniformIn(b, rng);
    if (contains(x)) return x;
  }
  throw CaseError(where_, "no point inside the region after " + std::to_string(most) + " random trials in its bounding box");
}

std::unique_ptr<Region> makeRegion(const Params& p, BuildContext& context) { return Factory<Region>::make(p, context); }

}  // namespace dpm
