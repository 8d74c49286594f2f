// E[r^3] of every size distribution (what turns volume fractions into number fractions) against Simpson's rule
// on its truncated density, and against the mean of its own draws.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <random>

#include "../mean_radius_cubed.hpp"
#include "core/diagnostics.hpp"
#include "engine/build_context.hpp"
#include "insertion/size_distribution.hpp"
#include "params/node.hpp"
#include "params/validate.hpp"
#include "registry/catalog.hpp"
#include "registry/factory.hpp"

using namespace dpm;

namespace {

std::unique_ptr<SizeDistribution> distribution(const std::string& yaml) {
  Spec root("test", "a size distribution");
  root.component("radius", "size_distribution", "the radius").shorthand("constant", "value");
  Diagnostics d;
  const auto node = readYaml("radius: " + yaml + "\n", "test.yaml", d);
  const Params p = validateTree(*node, root, catalog(), d);
  if (!d.empty()) throw CaseError(d);
  SpeciesTable species;
  std::mt19937_64 rng(1);
  BuildContext context(species, Box{Vec3::Zero(), Vec3::Ones()}, 1.0, rng, ".");
  return Factory<SizeDistribution>::make(p.section("radius"), context);
}

using test::meanRadiusCubed;

}  // namespace

TEST(SizeDistribution, MeanRadiusCubedMatchesQuadratureAndDraws) {
  const double mu = std::log(1.0), sigma = 0.3;
  struct Case {
    std::string yaml;
    double reference;
  };
  const std::vector<Case> cases{
      {"2", 8},
      {"{type: uniform, min: 0.5, max: 1.5}", meanRadiusCubed([](double) { return 1.0; }, 0.5, 1.5)},
      {"{type: uniform, min: 1, max: 1}", 1},
      // Cut at mean - 3 sd on the left but at 1e-3 mean never: symmetric.
      {"{type: normal, mean: 1, std: 0.2}",
       meanRadiusCubed([](double r) { return std::exp(-0.5 * std::pow((r - 1) / 0.2, 2)); }, 0.4, 1.6)},
      // Cut at 1e-3 mean on the left (mean - 3 sd would be negative): asymmetric, every moment term counts.
      {"{type: normal, mean: 1, std: 0.5}",
       meanRadiusCubed([](double r) { return std::exp(-0.5 * std::pow((r - 1) / 0.5, 2)); }, 1e-3, 2.5)},
      {"{type: log_normal, median: 1, sigma: 0.3}",
       meanRadiusCubed([&](double r) { return std::exp(-0.5 * std::pow((std::log(r) - mu) / sigma, 2)) / r; },
                    std::exp(mu - 3 * sigma), std::exp(mu + 3 * sigma))},
      {"{type: discrete, values: [1, 2], weights: [3, 1]}", (3 * 1 + 1 * 8) / 4.0},
  };
  for (const auto& c : cases) {
    const auto d = distribution(c.yaml);
    EXPECT_NEAR(d->meanRadiusCubed(), c.reference, 1e-9 * c.reference) << c.yaml;
    // The draws agree too: 400,000 of them, to 5 standard errors of their mean.
    std::mt19937_64 rng(5);
    constexpr int n = 400'000;
    double sum = 0, squares = 0;
    for (int k = 0; k < n; ++k) {
      const double r3 = std::pow(d->sample(rng), 3);
      sum += r3;
      squares += r3 * r3;
    }
    const double mean = sum / n, sd = std::sqrt(std::max(0.0, squares / n - mean * mean));
    EXPECT_NEAR(mean, d->meanRadiusCubed(), 5 * sd / std::sqrt(double(n)) + 1e-12) << c.yaml;
  }
}
