#include "insertion/size_distribution.hpp"

#include "core/diagnostics.hpp"
#include "registry/factory.hpp"

namespace dpm {
namespace {

class Constant final : public SizeDistribution {
 public:
  explicit Constant(double r) : r_(r) {}
  double sample(std::mt19937_64&) const override { return r_; }
  double largest() const override { return r_; }
  double smallest() const override { return r_; }

 private:
  double r_;
};

class Uniform final : public SizeDistribution {
 public:
  Uniform(double lo, double hi) : lo_(lo), hi_(hi) {}
  double sample(std::mt19937_64& rng) const override { return std::uniform_real_distribution<double>(lo_, hi_)(rng); }
  double largest() const override { return hi_; }
  double smallest() const override { return lo_; }

 private:
  double lo_, hi_;
};

}  // namespace

void registerSizeDistributions(Catalog& catalog) {
  catalog.kind("size_distribution", "distribution of particle radii; a bare number means 'constant'");
  {
    Spec s("constant", "every particle has the same radius");
    s.real("value", Dimension::Length(), "the radius").in(Range::positive());
    Factory<SizeDistribution>::add(catalog, "size_distribution", std::move(s), [](const Params& p, BuildContext&) {
      return std::make_unique<Constant>(p.real("value"));
    });
  }
  {
    Spec s("uniform", "radius uniformly distributed between min and max");
    s.real("min", Dimension::Length(), "smallest radius").in(Range::positive());
    s.real("max", Dimension::Length(), "largest radius").in(Range::positive());
    Factory<SizeDistribution>::add(catalog, "size_distribution", std::move(s), [](const Params& p, BuildContext&) {
      if (p.real("max") < p.real("min"))
        throw CaseError(p.whereOf("max"), "'max' of a uniform size distribution is smaller than 'min'");
      return std::make_unique<Uniform>(p.real("min"), p.real("max"));
    });
  }
}

}  // namespace dpm
