// Region 'sphere': a ball.
#include <numbers>

#include "regions/region.hpp"
#include "registry/factory.hpp"

namespace dpm {
namespace {

class SphereRegion final : public Region {
 public:
  SphereRegion(const Vec3& centre, double radius, SourceLocation where)
      : Region(std::move(where)), centre_(centre), radius_(radius) {}
  bool contains(const Vec3& x) const override { return (x - centre_).squaredNorm() <= radius_ * radius_; }
  double signedDistance(const Vec3& x) const override { return (x - centre_).norm() - radius_; }
  Box bounds() const override { return {(centre_.array() - radius_).matrix(), (centre_.array() + radius_).matrix()}; }

 protected:
  std::optional<RegionVolume> analyticVolume() const override {
    return RegionVolume{4.0 / 3.0 * std::numbers::pi * radius_ * radius_ * radius_};
  }

 private:
  Vec3 centre_;
  double radius_;
};

}  // namespace

void registerSphereRegion(Catalog& catalog) {
  Spec s("sphere", "a ball");
  s.vector("centre", Dimension::Length(), "centre of the ball");
  s.real("radius", Dimension::Length(), "radius of the ball").in(Range::positive());
  Factory<Region>::add(catalog, "region", std::move(s), [](const Params& p, BuildContext&) -> std::unique_ptr<Region> {
    return std::make_unique<SphereRegion>(p.vector("centre"), p.real("radius"), p.where);
  });
}

}  // namespace dpm
