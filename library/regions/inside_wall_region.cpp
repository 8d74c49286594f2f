// Region 'inside_wall': the solid a wall encloses, as the wall answers it (Wall::solid): the inside of a cylinder
// (rho < radius, whichever side its particles are on) and the convex solid of an intersection. A plane, a polygon,
// a mesh (no inside test for its triangles) and an axisymmetric shell have none and are refused when the case is
// checked. The region is the wall's solid where the wall is at the start: it does not follow a moving wall.
// Unbounded solids (a cylinder, an open intersection) are cut to the domain, like a half_space.
#include "core/diagnostics.hpp"
#include "engine/build_context.hpp"
#include "params/common_specs.hpp"
#include "regions/region.hpp"
#include "registry/factory.hpp"
#include "walls/wall.hpp"

namespace dpm {
namespace {

class InsideWallRegion final : public Region {
 public:
  InsideWallRegion(WallSolid solid, const Box& domain, SourceLocation where)
      : Region(std::move(where)), solid_(std::move(solid)), domain_(domain) {
    bounds_ = {solid_.bounds.min.cwiseMax(domain.min), solid_.bounds.max.cwiseMin(domain.max)};
  }
  bool contains(const Vec3& x) const override { return solid_.signedDistance(x) <= 0; }
  double signedDistance(const Vec3& x) const override { return solid_.signedDistance(x); }
  Box bounds() const override { return bounds_; }
  bool meetsDomain() const { return bounds_.hasVolume(); }

 protected:
  // Exact where the wall's kind knows its volume within the domain; else Monte Carlo in the bounds.
  std::optional<RegionVolume> analyticVolume() const override {
    if (!solid_.volumeWithin) return std::nullopt;
    const auto v = solid_.volumeWithin(domain_);
    if (!v) return std::nullopt;
    return RegionVolume{*v};
  }

 private:
  WallSolid solid_;
  Box domain_;
  Box bounds_;
};

}  // namespace

void registerInsideWallRegion(Catalog& catalog) {
  Spec s("inside_wall", "the solid inside a wall: a cylinder's inside (distance from the axis below its radius) or an "
                        "intersection's convex solid, where the wall is at the start; cut to the domain if unbounded");
  declareWallIndex(s);
  Factory<Region>::add(catalog, "region", std::move(s), [](const Params& p, BuildContext& context) -> std::unique_ptr<Region> {
    const std::size_t k = context.wallIndex(p);
    if (!context.walls)
      throw CaseError(p.whereOf("wall"), "walls[" + std::to_string(k) + "] could not be built (see above): no inside to take");
    const auto solid = (*context.walls)[k]->solid();
    if (!solid)
      throw CaseError(p.whereOf("wall"), "walls[" + std::to_string(k) + "] ('" + context.wallTypes[k] +
                                             "') has no inside to test points against; inside_wall takes a 'cylinder' "
                                             "or an 'intersection' wall");
    auto region = std::make_unique<InsideWallRegion>(*solid, context.domain, p.where);
    if (!region->meetsDomain())
      throw CaseError(p.whereOf("wall"), "the inside of walls[" + std::to_string(k) + "] does not meet the simulation "
                                         "domain: the region is empty");
    return region;
  });
}

}  // namespace dpm
