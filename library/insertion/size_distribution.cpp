#include "insertion/size_distribution.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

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
  double meanRadiusCubed() const override { return r_ * r_ * r_; }

 private:
  double r_;
};

class Uniform final : public SizeDistribution {
 public:
  Uniform(double lo, double hi) : lo_(lo), hi_(hi) {}
  double sample(std::mt19937_64& rng) const override { return std::uniform_real_distribution<double>(lo_, hi_)(rng); }
  double largest() const override { return hi_; }
  double smallest() const override { return lo_; }
  // The mean of r^3 over [lo, hi]: (hi^4 - lo^4) / (4 (hi - lo)), written so that lo = hi needs no division.
  double meanRadiusCubed() const override { return (lo_ + hi_) * (lo_ * lo_ + hi_ * hi_) / 4; }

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
  // The third moment of the normal truncated to [lo, hi], from the moments m_k of the standard normal
  // truncated to [a, b]: m_k = (k - 1) m_(k-2) + (a^(k-1) phi(a) - b^(k-1) phi(b)) / P.
  double meanRadiusCubed() const override {
    const double a = (lo_ - mean_) / sd_, b = (hi_ - mean_) / sd_;
    const auto phi = [](double z) { return std::exp(-0.5 * z * z) / std::sqrt(2 * std::numbers::pi); };
    const auto Phi = [](double z) { return 0.5 * std::erfc(-z / std::sqrt(2.0)); };
    const double P = Phi(b) - Phi(a);
    const double m1 = (phi(a) - phi(b)) / P;
    const double m2 = 1 + (a * phi(a) - b * phi(b)) / P;
    const double m3 = 2 * m1 + (a * a * phi(a) - b * b * phi(b)) / P;
    const double mu = mean_, s = sd_;
    return mu * mu * mu + 3 * mu * mu * s * m1 + 3 * mu * s * s * m2 + s * s * s * m3;
  }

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
  // E[exp(3 Z)] for Z normal (mu, sigma) truncated to mu +- 3 sigma: the untruncated exp(3 mu + 9 sigma^2 / 2)
  // times the share of the shifted normal (mean 3 sigma^2 further) inside the cut over that of Z.
  double meanRadiusCubed() const override {
    const auto Phi = [](double z) { return 0.5 * std::erfc(-z / std::sqrt(2.0)); };
    const double inside = Phi(3.0) - Phi(-3.0);
    return std::exp(3 * mu_ + 4.5 * sigma_ * sigma_) * (Phi(3 - 3 * sigma_) - Phi(-3 - 3 * sigma_)) / inside;
  }

 private:
  double mu_, sigma_;
};

// A discrete list of radii with weights (by number): bi- and polydisperse mixtures.
class Discrete final : public SizeDistribution {
 public:
  Discrete(std::vector<double> radii, const std::vector<double>& weights)
      : radii_(std::move(radii)), pick_(weights.begin(), weights.end()) {
    double total = 0;
    for (std::size_t k = 0; k < radii_.size(); ++k) {
      meanCubed_ += weights[k] * radii_[k] * radii_[k] * radii_[k];
      total += weights[k];
    }
    meanCubed_ /= total;
  }
  double sample(std::mt19937_64& rng) const override {
    if (radii_.size() == 1) return radii_[0];
    auto pick = pick_;  // std::discrete_distribution::operator() is not const
    return radii_[static_cast<std::size_t>(pick(rng))];
  }
  double largest() const override { return *std::max_element(radii_.begin(), radii_.end()); }
  double smallest() const override { return *std::min_element(radii_.begin(), radii_.end()); }
  double meanRadiusCubed() const override { return meanCubed_; }

 private:
  std::vector<double> radii_;
  std::discrete_distribution<int> pick_;
  double meanCubed_ = 0;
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
