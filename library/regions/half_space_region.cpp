// Region 'half_space': every point behind a plane (the side its outward normal points away from). Unbounded:
// its bounds and volume are those of its part of the simulation domain.
#include <cmath>

#include "core/diagnostics.hpp"
#include "engine/build_context.hpp"
#include "regions/region.hpp"
#include "registry/factory.hpp"

namespace dpm {
namespace {

// The box around the part of `box` behind the plane through p with unit normal n: around the box's corners
// behind the plane and the points where the box's edges cross it. Empty (min above max) when none is.
Box boundsBehindPlane(const Box& box, const Vec3& p, const Vec3& n) {
  Box out{Vec3::Constant(INFINITY), Vec3::Constant(-INFINITY)};
  const auto include = [&](const Vec3& x) {
    out.min = out.min.cwiseMin(x);
    out.max = out.max.cwiseMax(x);
  };
  const auto corner = [&](int k) {
    return Vec3(k & 1 ? box.max.x() : box.min.x(), k & 2 ? box.max.y() : box.min.y(), k & 4 ? box.max.z() : box.min.z());
  };
  for (int k = 0; k < 8; ++k) {
    const Vec3 a = corner(k);
    const double da = (a - p).dot(n);
    if (da <= 0) include(a);
    for (int axis = 0; axis < 3; ++axis) {  // the edges from this corner towards higher coordinates
      if (k & (1 << axis)) continue;
      const Vec3 b = corner(k | (1 << axis));
      const double db = (b - p).dot(n);
      if ((da < 0) != (db < 0)) include(a + (da / (da - db)) * (b - a));
    }
  }
  return out;
}

class HalfSpaceRegion final : public Region {
 public:
  HalfSpaceRegion(const Vec3& point, const Vec3& normal, const Box& domain, SourceLocation where)
      : Region(std::move(where)), point_(point), normal_(normal.normalized()),
        bounds_(boundsBehindPlane(domain, point_, normal_)) {}
  bool contains(const Vec3& x) const override { return (x - point_).dot(normal_) <= 0; }
  double signedDistance(const Vec3& x) const override { return (x - point_).dot(normal_); }
  Box bounds() const override { return bounds_; }
  bool meetsDomain() const { return bounds_.hasVolume(); }

 protected:
  // A plane normal to a coordinate axis cuts the domain into a box; an oblique one is left to Monte Carlo.
  std::optional<RegionVolume> analyticVolume() const override {
    if ((normal_.array().abs() == 1.0).any()) return RegionVolume{bounds_.size().prod()};
    return std::nullopt;
  }

 private:
  Vec3 point_, normal_;
  Box bounds_;
};

}  // namespace

void registerHalfSpaceRegion(Catalog& catalog) {
  Spec s("half_space", "every point behind a plane; its volume and bounds are those of its part of the domain");
  s.vector("point", Dimension::Length(), "a point on the plane");
  s.vector("normal", Dimension::none(), "outward normal: the region is the side it points away from (normalised on load)");
  Factory<Region>::add(catalog, "region", std::move(s), [](const Params& p, BuildContext& context) -> std::unique_ptr<Region> {
    if (!(p.vector("normal").norm() > 0))
      throw CaseError(p.whereOf("normal"), "'normal' of a half_space region must not be zero");
    auto region = std::make_unique<HalfSpaceRegion>(p.vector("point"), p.vector("normal"), context.domain, p.where);
    if (!region->meetsDomain())
      throw CaseError(p.whereOf("point"), "the half_space region does not meet the simulation domain: it is empty");
    return region;
  });
}

}  // namespace dpm
