// Regions made of other regions: 'intersection', 'union' and 'complement' (within the simulation domain).
#include <algorithm>
#include <vector>

#include "core/diagnostics.hpp"
#include "core/text.hpp"
#include "engine/build_context.hpp"
#include "regions/region.hpp"
#include "regions/region_key.hpp"
#include "registry/factory.hpp"

namespace dpm {
namespace {

using Parts = std::vector<std::unique_ptr<Region>>;

bool isEmpty(const Box& b) { return (b.max.array() < b.min.array()).any(); }
bool overlap(const Box& a, const Box& b) {
  return (a.min.array() < b.max.array()).all() && (b.min.array() < a.max.array()).all();
}

class IntersectionRegion final : public Region {
 public:
  IntersectionRegion(Parts parts, const Box& bounds, SourceLocation where)
      : Region(std::move(where)), parts_(std::move(parts)), bounds_(bounds) {}
  bool contains(const Vec3& x) const override {
    return std::all_of(parts_.begin(), parts_.end(), [&](const auto& r) { return r->contains(x); });
  }
  double signedDistance(const Vec3& x) const override {
    double sd = -INFINITY;
    for (const auto& r : parts_) sd = std::max(sd, r->signedDistance(x));
    return sd;
  }
  Box bounds() const override { return bounds_; }
  // Boxes meet in a box: insertion then keeps the box's own sampling.
  std::optional<Box> asBox() const override {
    for (const auto& r : parts_)
      if (!r->asBox()) return std::nullopt;
    return bounds_;
  }

 protected:
  std::optional<RegionVolume> analyticVolume() const override {
    if (const auto box = asBox()) return RegionVolume{box->size().prod()};
    return std::nullopt;
  }

 private:
  Parts parts_;
  Box bounds_;
};

class UnionRegion final : public Region {
 public:
  UnionRegion(Parts parts, SourceLocation where) : Region(std::move(where)), parts_(std::move(parts)) {
    bounds_ = parts_.front()->bounds();
    for (const auto& r : parts_) {
      bounds_.min = bounds_.min.cwiseMin(r->bounds().min);
      bounds_.max = bounds_.max.cwiseMax(r->bounds().max);
    }
  }
  bool contains(const Vec3& x) const override {
    return std::any_of(parts_.begin(), parts_.end(), [&](const auto& r) { return r->contains(x); });
  }
  double signedDistance(const Vec3& x) const override {
    double sd = INFINITY;
    for (const auto& r : parts_) sd = std::min(sd, r->signedDistance(x));
    return sd;
  }
  Box bounds() const override { return bounds_; }

 protected:
  // Parts whose bounds do not overlap add up; otherwise Monte Carlo.
  std::optional<RegionVolume> analyticVolume() const override {
    RegionVolume sum;
    for (std::size_t i = 0; i < parts_.size(); ++i)
      for (std::size_t j = i + 1; j < parts_.size(); ++j)
        if (overlap(parts_[i]->bounds(), parts_[j]->bounds())) return std::nullopt;
    for (const auto& r : parts_) {
      const RegionVolume& v = r->volume();
      sum.value += v.value;
      sum.standardError = std::hypot(sum.standardError, v.standardError);
      sum.samples += v.samples;
    }
    return sum;
  }

 private:
  Parts parts_;
  Box bounds_;
};

class ComplementRegion final : public Region {
 public:
  ComplementRegion(std::unique_ptr<Region> inner, const Box& domain, SourceLocation where)
      : Region(std::move(where)), inner_(std::move(inner)), domain_(domain) {}
  bool contains(const Vec3& x) const override { return !inner_->contains(x); }
  double signedDistance(const Vec3& x) const override { return -inner_->signedDistance(x); }
  Box bounds() const override { return domain_; }

 protected:
  // The domain less the region, when the region lies within the domain; otherwise Monte Carlo in the domain.
  std::optional<RegionVolume> analyticVolume() const override {
    if (!domain_.contains(inner_->bounds())) return std::nullopt;
    RegionVolume v = inner_->volume();
    v.value = domain_.size().prod() - v.value;
    return v;
  }

 private:
  std::unique_ptr<Region> inner_;
  Box domain_;
};

Parts buildParts(const Params& p, BuildContext& context) {
  Parts parts;
  for (const auto& item : p.list("regions")) parts.push_back(makeRegion(item, context));
  return parts;
}

std::string describe(const Box& b) {
  const auto point = [](const Vec3& x) {
    return "[" + formatNumber(x.x()) + ", " + formatNumber(x.y()) + ", " + formatNumber(x.z()) + "]";
  };
  return point(b.min) + " to " + point(b.max) + " m";
}

std::unique_ptr<Region> makeIntersection(const Params& p, BuildContext& context) {
  Parts parts = buildParts(p, context);
  Box bounds = parts.front()->bounds();
  for (std::size_t k = 1; k < parts.size(); ++k) {
    const Box next = parts[k]->bounds();
    bounds = {bounds.min.cwiseMax(next.min), bounds.max.cwiseMin(next.max)};
    if (isEmpty(bounds))
      throw CaseError(p.list("regions")[k].where, "the intersection is empty: region " + std::to_string(k + 1) +
                                                      " (within " + describe(next) +
                                                      ") lies apart from the regions before it");
  }
  auto region = std::make_unique<IntersectionRegion>(std::move(parts), bounds, p.where);
  // Bounds that overlap do not make the regions overlap (two balls in the corners of a box): Monte Carlo
  // tells, once, at build time.
  if (!(region->volume().value > 0))
    throw CaseError(p.whereOf("regions"), "the intersection is empty: none of " +
                                              std::to_string(Region::kVolumeSamples) +
                                              " random points of its bounding box " + describe(bounds) +
                                              " lies inside every region");
  return region;
}

}  // namespace

void registerCombinedRegions(Catalog& catalog) {
  {
    Spec s("intersection", "the points inside every one of several regions");
    s.componentList("regions", "region", "the regions (at least two)");
    Factory<Region>::add(catalog, "region", std::move(s), [](const Params& p, BuildContext& c) -> std::unique_ptr<Region> {
      if (p.list("regions").size() < 2)
        throw CaseError(p.whereOf("regions"), "an intersection needs at least two regions in 'regions'");
      return makeIntersection(p, c);
    });
  }
  {
    Spec s("union", "the points inside any of several regions");
    s.componentList("regions", "region", "the regions (at least two)");
    Factory<Region>::add(catalog, "region", std::move(s), [](const Params& p, BuildContext& c) -> std::unique_ptr<Region> {
      if (p.list("regions").size() < 2)
        throw CaseError(p.whereOf("regions"), "a union needs at least two regions in 'regions'");
      return std::make_unique<UnionRegion>(buildParts(p, c), p.where);
    });
  }
  {
    Spec s("complement", "the points outside a region; its volume and bounds are those within the simulation domain");
    regionKey(s, "region", "the region left out");
    Factory<Region>::add(catalog, "region", std::move(s), [](const Params& p, BuildContext& c) -> std::unique_ptr<Region> {
      auto inner = makeRegion(p.section("region"), c);
      if (const auto box = inner->asBox(); box && box->contains(c.domain))
        throw CaseError(p.whereOf("region"), "the complement is empty: the region " + describe(*box) +
                                                 " covers the whole domain");
      return std::make_unique<ComplementRegion>(std::move(inner), c.domain, p.where);
    });
  }
}

}  // namespace dpm
