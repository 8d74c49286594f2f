// Region 'box': an axis-aligned box, the region every inserter and delete_box took before regions had types.
#include "core/diagnostics.hpp"
#include "params/common_specs.hpp"
#include "regions/region.hpp"
#include "registry/factory.hpp"

namespace dpm {
namespace {

class BoxRegion final : public Region {
 public:
  BoxRegion(const Box& box, SourceLocation where) : Region(std::move(where)), box_(box) {}
  bool contains(const Vec3& x) const override { return box_.contains(x); }
  double signedDistance(const Vec3& x) const override {
    // Per axis, how far x is beyond the nearer face (negative inside).
    const Vec3 beyond = (x - box_.centre()).cwiseAbs() - 0.5 * box_.size();
    return beyond.cwiseMax(0.0).norm() + std::min(beyond.maxCoeff(), 0.0);
  }
  Box bounds() const override { return box_; }
  std::optional<Box> asBox() const override { return box_; }

 protected:
  std::optional<RegionVolume> analyticVolume() const override { return RegionVolume{box_.size().prod()}; }

 private:
  Box box_;
};

}  // namespace

void registerBoxRegion(Catalog& catalog) {
  Factory<Region>::add(catalog, "region", boxSpec(), [](const Params& p, BuildContext&) -> std::unique_ptr<Region> {
    // The message of the box sections that came before (the key is 'region' wherever a box is written bare).
    if ((p.vector("max").array() <= p.vector("min").array()).any())
      throw CaseError(p.whereOf("max"), "'max' of 'region' must be above 'min' in every axis");
    return std::make_unique<BoxRegion>(Box{p.vector("min"), p.vector("max")}, p.where);
  });
}

}  // namespace dpm
