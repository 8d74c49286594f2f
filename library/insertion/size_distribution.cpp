#include "insertion/size_distribution.hpp"

#include <algorithm>
#include <cmath>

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

// A normal distribution cut off at three standard deviations (and above zero), so that the largest
// radius, which sizes the neighbour search, is known.
class Normal final : public SizeDistribution {
 public:
  Normal(double mean, double sd) : mean_(mean), sd_(sd), lo_(std::max(mean - 3 * sd, 1e-3 * mean)), hi_(mean + 3 * sd) {}
  double sample(std::mt19937_64& rng) const override {
    std::normal_distribution<double> d(mean_, sd_);
    for (;;) {
      const double r = d(rng);
      if (r >= lo_ && r <= hi_) return r;
    }
  }
  double largest() const override { return hi_; }
  double smallest() const override { return lo_; }

 private:
  double mean_, sd_, lo_, hi_;
};

// Log-normal: ln(r) normal with the given median exp(mu) and sigma, cut off at three sigma.
class LogNormal final : public SizeDistribution {
 public:
  LogNormal(double median, double sigma) : mu_(std::log(median)), sigma_(sigma) {}
  double sample(std::mt19937_64& rng) const override {
    std::normal_distribution<double> d(mu_, sigma_);
    for (;;) {
      const double z = d(rng);
      if (std::abs(z - mu_) <= 3 * sigma_) return std::exp(z);
    }
  }
  double largest() const override { return std::exp(mu_ + 3 * sigma_); }
  double smallest() const override { return std::exp(mu_ - 3 * sigma_); }

 private:
  double mu_, sigma_;
};

// A discrete list of radii with weights (by number): bi- and polydisperse mixtures.
class Discrete final : public SizeDistribution {
 public:
  Discrete(std::vector<double> radii, const std::vector<double>& weights)
      : radii_(std::move(radii)), pick_(weights.begin(), weights.end()) {}
  double sample(std::mt19937_64& rng) const override {
    if (radii_.size() == 1) return radii_[0];
    auto pick = pick_;  // std::discrete_distribution::operator() is not const
    return radii_[static_cast<std::size_t>(pick(rng))];
  }
  double largest() const override { return *std::max_element(radii_.begin(), radii_.end()); }
  double smallest() const override { return *std::min_element(radii_.begin(), radii_.end()); }

 private:
  std::vector<double> radii_;
  std::discrete_distribution<int> pick_;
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
  {
    Spec s("normal", "normally distributed radius, cut off at three standard deviations");
    s.real("mean", Dimension::Length(), "mean radius").in(Range::positive());
    s.real("std", Dimension::Length(), "standard deviation").in(Range::positive());
    Factory<SizeDistribution>::add(catalog, "size_distribution", std::move(s), [](const Params& p, BuildContext&) {
      return std::make_unique<Normal>(p.real("mean"), p.real("std"));
    });
  }
  {
    Spec s("log_normal", "log-normally distributed radius (ln r normal), cut off at three sigma");
    s.real("median", Dimension::Length(), "median radius exp(mu)").in(Range::positive());
    s.real("sigma", Dimension::none(), "standard deviation of ln(r)").in(Range::positive());
    Factory<SizeDistribution>::add(catalog, "size_distribution", std::move(s), [](const Params& p, BuildContext&) {
      return std::make_unique<LogNormal>(p.real("median"), p.real("sigma"));
    });
  }
  {
    Spec s("discrete", "a list of radii with weights by number (bi- and polydisperse mixtures)");
    s.reals("values", Dimension::Length(), "the radii").in(Range::positive());
    s.reals("weights", Dimension::none(), "relative number of each radius (default: equal)").optional().in(Range::nonNegative());
    Factory<SizeDistribution>::add(catalog, "size_distribution", std::move(s), [](const Params& p, BuildContext&) {
      const auto& values = p.reals("values");
      const std::vector<double> weights = p.has("weights") ? p.reals("weights") : std::vector<double>(values.size(), 1.0);
      if (weights.size() != values.size())
        throw CaseError(p.whereOf("weights"), "'weights' must have one entry per value (" + std::to_string(values.size()) + ")");
      double total = 0;
      for (double w : weights) total += w;
      if (total <= 0) throw CaseError(p.whereOf("weights"), "'weights' must not all be zero");
      return std::make_unique<Discrete>(values, weights);
    });
  }
}

}  // namespace dpm
