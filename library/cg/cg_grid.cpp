#include "cg/cg_grid.hpp"

#include <algorithm>

#include "core/periodic_wrap.hpp"

namespace dpm {

CgGrid::CgGrid(std::vector<CgAxis> resolved, const Vec3& averagedLo, const Vec3& averagedHi,
               std::array<bool, 3> periodic, const Vec3& periodStart, const Vec3& period)
    : axes_(std::move(resolved)), averagedLo_(averagedLo), averagedHi_(averagedHi), periodic_(periodic),
      periodStart_(periodStart), period_(period) {
  for (const CgAxis& a : axes_) {
    averaged_[static_cast<std::size_t>(a.axis)] = false;
    points_ *= a.points;
    cellVolume_ *= a.spacing();
  }
  for (int ax = 0; ax < 3; ++ax)
    if (averaged_[static_cast<std::size_t>(ax)]) averagedExtent_ *= averagedHi_[ax] - averagedLo_[ax];
  cellVolume_ *= averagedExtent_;
}

bool CgGrid::inAveragedRange(const Vec3& x) const {
  for (int ax = 0; ax < 3; ++ax) {
    const auto a = static_cast<std::size_t>(ax);
    if (!averaged_[a]) continue;
    const double c = periodic_[a] ? wrapIntoPeriod(x[ax], periodStart_[ax], period_[ax]) : x[ax];
    if (c < averagedLo_[ax] || c > averagedHi_[ax]) return false;
  }
  return true;
}

std::array<long, 3> CgGrid::indices(long flat) const {
  std::array<long, 3> k{{0, 0, 0}};
  for (std::size_t a = 0; a < axes_.size(); ++a) {
    k[a] = flat % axes_[a].points;
    flat /= axes_[a].points;
  }
  return k;
}

// The points of axis k whose coordinate is within `reach` of [start, end] (or of its images one period away
// along a periodic axis), with their offset from the image of `start`.
void CgGrid::collect(int k, double start, double end, double reach) const {
  const CgAxis& a = axes_[static_cast<std::size_t>(k)];
  auto& out = scratch_[static_cast<std::size_t>(k)];
  out.clear();
  const double h = a.spacing();
  const double lo = std::min(start, end) - reach, hi = std::max(start, end) + reach;
  for (int m = a.periodic ? -1 : 0; m <= (a.periodic ? 1 : 0); ++m) {
    const double shift = m * a.period;
    const auto [first, last] = cgCentresWithin(lo + shift, hi + shift, a.lo, h, a.points);
    for (long i = first; i <= last; ++i) out.push_back({i, a.coordinate(i) - (start + shift)});
  }
}

}  // namespace dpm
