// Issue 11, independent references for insertion: the size distributions' statistics against their analytic
// (truncated) moments, and rate insertion's window and behaviour in a full region against the rate integral.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <set>

#include "case_helpers.hpp"

using namespace dpm;

namespace {

// 34^3 = 39304 radii, drawn one per site by a simple cubic lattice (the lattice draws nothing else when there
// is one species, so these are consecutive draws of the distribution).
std::vector<double> latticeRadii(const std::string& name, const std::string& radius, double spacing) {
  const double side = 34 * spacing;
  const std::string yaml =
      "simulation: {end_time: 1, time_step: 1e-4, domain: {min: [0, 0, 0], max: [" + std::to_string(side * 1.01) +
      ", " + std::to_string(side * 1.01) + ", " + std::to_string(side * 1.01) + "]}}\n"
      "species: [{name: a, density: 1000}]\n"
      "contact_laws: [{normal: {type: linear_spring_dashpot, restitution: 0.5, contact_duration: 1e-2}}]\n"
      "particles: [{type: lattice, species: [a], radius: " + radius + ", spacing: " + std::to_string(spacing) +
      ", region: {min: [0, 0, 0], max: [" + std::to_string(side * 1.001) + ", " + std::to_string(side * 1.001) +
      ", " + std::to_string(side * 1.001) + "]}}]\n";
  RunPlan plan = test::planFromYaml(name, yaml);
  const auto& p = plan.simulation->particles();
  return {p.radius.begin(), p.radius.begin() + static_cast<std::ptrdiff_t>(p.owned())};
}

struct Sample {
  double n, mean, var, m4, lo, hi;  // m4: fourth central moment, for the standard error of the variance
};
Sample statistics(const std::vector<double>& r) {
  Sample s{static_cast<double>(r.size()), 0, 0, 0, *std::min_element(r.begin(), r.end()),
           *std::max_element(r.begin(), r.end())};
  for (double x : r) s.mean += x / s.n;
  for (double x : r) s.var += (x - s.mean) * (x - s.mean) / (s.n - 1), s.m4 += std::pow(x - s.mean, 4) / s.n;
  return s;
}

double Phi(double x) { return 0.5 * std::erfc(-x / std::numbers::sqrt2); }
double phi(double x) { return std::exp(-0.5 * x * x) / std::sqrt(2 * std::numbers::pi); }

// Mean and variance against the analytic values, each to 5 standard errors: SE(mean) = sigma / sqrt(n),
// SE(variance) = sqrt((m4 - sigma^4) / n) (the large-sample variance of the sample variance). A correct
// sampler fails one of these with probability about 1e-6; a wrong sigma or a clamp instead of a re-draw moves
// them by tens of standard errors.
void expectMoments(const Sample& s, double mean, double var) {
  EXPECT_NEAR(s.mean, mean, 5 * std::sqrt(var / s.n)) << "mean";
  EXPECT_NEAR(s.var, var, 5 * std::sqrt((s.m4 - var * var) / s.n)) << "variance";
}

}  // namespace

TEST(ReferenceSizeDistribution, ConstantIsExactlyTheValue) {
  const Sample s = statistics(latticeRadii("ref_constant", "{type: constant, value: 1 mm}", 0.0025));
  EXPECT_EQ(s.n, 39304);
  EXPECT_DOUBLE_EQ(s.lo, 1e-3);
  EXPECT_DOUBLE_EQ(s.hi, 1e-3);
}

// Uniform on [a, b]: mean (a + b) / 2, variance (b - a)^2 / 12; the extremes within (b - a) / 1000 of the bounds
// (probability of missing a band of that width in 39304 draws: exp(-39), none).
TEST(ReferenceSizeDistribution, UniformMomentsAndBounds) {
  const double a = 0.8e-3, b = 1.2e-3;
  const Sample s = statistics(latticeRadii("ref_uniform", "{type: uniform, min: 0.8 mm, max: 1.2 mm}", 0.0025));
  expectMoments(s, 0.5 * (a + b), (b - a) * (b - a) / 12);
  EXPECT_GE(s.lo, a);
  EXPECT_LE(s.hi, b);
  EXPECT_LT(s.lo, a + (b - a) / 1000);
  EXPECT_GT(s.hi, b - (b - a) / 1000);
}

// Normal (mu, sigma) cut off at mu +- 3 sigma as docs/case-reference.md says, sampled by re-drawing (the code):
// the truncated normal on [alpha, beta] (in units of sigma about mu) has mean mu + sigma (phi(alpha) - phi(beta)) / Z
// and variance sigma^2 [1 + (alpha phi(alpha) - beta phi(beta)) / Z - ((phi(alpha) - phi(beta)) / Z)^2],
// Z = Phi(beta) - Phi(alpha) (Johnson, Kotz & Balakrishnan, Continuous Univariate Distributions vol. 1, ch. 13).
// Symmetric at 3 sigma: the mean is mu, the variance 0.9733 sigma^2 (a clamp would give 0.9866... and spikes
// at the bounds: no sample may sit exactly on a bound).
TEST(ReferenceSizeDistribution, NormalIsTruncatedAtThreeSigmaAndRedrawn) {
  const double mu = 1e-3, sigma = 0.15e-3;
  const auto r = latticeRadii("ref_normal", "{type: normal, mean: 1 mm, std: 0.15 mm}", 0.003);
  const Sample s = statistics(r);
  const double Z = Phi(3) - Phi(-3);
  expectMoments(s, mu, sigma * sigma * (1 - 2 * 3 * phi(3) / Z));
  EXPECT_GE(s.lo, mu - 3 * sigma);
  EXPECT_LE(s.hi, mu + 3 * sigma);
  EXPECT_EQ(std::count(r.begin(), r.end(), mu + 3 * sigma) + std::count(r.begin(), r.end(), mu - 3 * sigma), 0);
}

// A wide normal (sigma = mean / 2): mu - 3 sigma is negative, and the code cuts at 1e-3 mu instead (radii stay
// positive; docs/case-reference.md says only "cut off at three standard deviations"). The truncated moments on
// [1e-3 mu, mu + 3 sigma] with the formula above: the mean is 1.026 mu, not `mean`.
TEST(ReferenceSizeDistribution, WideNormalIsCutAboveZero) {
  const double mu = 1e-3, sigma = 0.5e-3;
  const Sample s = statistics(latticeRadii("ref_normal_wide", "{type: normal, mean: 1 mm, std: 0.5 mm}", 0.0051));
  const double alpha = (1e-3 * mu - mu) / sigma, beta = 3;
  const double Z = Phi(beta) - Phi(alpha), shift = (phi(alpha) - phi(beta)) / Z;
  expectMoments(s, mu + sigma * shift, sigma * sigma * (1 + (alpha * phi(alpha) - beta * phi(beta)) / Z - shift * shift));
  EXPECT_GE(s.lo, 1e-3 * mu);
  EXPECT_LE(s.hi, mu + 3 * sigma);
}

// Log-normal: ln r normal with mean ln(median) and standard deviation sigma (the documented parameters), cut off
// at 3 sigma. The moments of the truncated log-normal: E[r^k] = exp(k mu + k^2 s^2 / 2) [Phi(3 - k s) -
// Phi(-3 - k s)] / [Phi(3) - Phi(-3)] (complete the square in the Gaussian integral). The median is exp(mu):
// the sample median within 5 standard errors, SE = 1 / (2 f(median) sqrt(n)) with f the truncated density there.
TEST(ReferenceSizeDistribution, LogNormalMomentsMedianAndBounds) {
  const double median = 1e-3, sg = 0.25, mu = std::log(median);
  auto r = latticeRadii("ref_log_normal", "{type: log_normal, median: 1 mm, sigma: 0.25}", 0.0043);
  const Sample s = statistics(r);
  const double Z = Phi(3) - Phi(-3);
  const auto moment = [&](double k) { return std::exp(k * mu + k * k * sg * sg / 2) * (Phi(3 - k * sg) - Phi(-3 - k * sg)) / Z; };
  expectMoments(s, moment(1), moment(2) - moment(1) * moment(1));
  EXPECT_GE(s.lo, std::exp(mu - 3 * sg));
  EXPECT_LE(s.hi, std::exp(mu + 3 * sg));
  std::nth_element(r.begin(), r.begin() + static_cast<std::ptrdiff_t>(r.size() / 2), r.end());
  const double density = phi(0) / (Z * median * sg);  // of r at the median
  EXPECT_NEAR(r[r.size() / 2], median, 5 / (2 * density * std::sqrt(s.n)));
}

// Discrete radii with weights by number: each radius's frequency within 5 binomial standard errors of
// w_k / sum w, and the mean and variance of the mixture exactly from the weights.
TEST(ReferenceSizeDistribution, DiscreteFrequenciesFollowTheWeights) {
  const std::vector<double> values = {1e-3, 1.5e-3, 2e-3}, weights = {1, 2, 5};
  const auto r = latticeRadii("ref_discrete", "{type: discrete, values: [1 mm, 1.5 mm, 2 mm], weights: [1, 2, 5]}", 0.0041);
  const double n = static_cast<double>(r.size());
  double mean = 0, second = 0;
  for (std::size_t k = 0; k < 3; ++k) {
    const double p = weights[k] / 8, count = static_cast<double>(std::count(r.begin(), r.end(), values[k]));
    EXPECT_NEAR(count / n, p, 5 * std::sqrt(p * (1 - p) / n)) << "radius " << values[k];
    mean += p * values[k], second += p * values[k] * values[k];
  }
  EXPECT_EQ(std::set<double>(r.begin(), r.end()).size(), 3u);
  expectMoments(statistics(r), mean, second - mean * mean);
}

// ---------------------------------------------------------------------------------------------------------------
// Rate insertion. The reference is the integral of the rate over the part of the window [start, stop] that has
// passed: the inserter carries the fractional particle it owes from step to step, so the count is that integral
// rounded down, to +-1 (round-off in the running sum can put a whole number either side).
namespace {
std::string rateCase(const std::string& insertion, const std::string& extra = "", const std::string& gravity = "0") {
  return "simulation: {end_time: 1, time_step: 1e-4, gravity: [0, 0, " + gravity + "], "
         "domain: {min: [0, 0, -0.5], max: [0.1, 0.1, 0.1]}}\n"
         "species: [{name: a, density: 2500}]\n"
         "contact_laws: [{normal: {type: linear_spring_dashpot, restitution: 0.5, contact_duration: 2e-3}}]\n"
         "particles: [" + insertion + "]\n" + extra;
}
}  // namespace

// Window [0.05005, 0.15] s at 1000 per second: nothing in the steps that end by `start`, nothing added in the
// steps that begin at or after `stop`, and in between the count follows 1000 (t - start) to +-1. `start` falls
// inside a step on purpose (the step that straddles it may count its whole length: one step is 0.1 particle).
TEST(ReferenceRateInsertion, StartAndStopAreHonouredAndTheCountFollowsTheRate) {
  RunPlan plan = test::planFromYaml("ref_rate_window", rateCase(
      "{type: rate_box, species: [a], radius: 1 mm, rate: 1000, start: 0.05005, stop: 0.15, "
      "region: {min: [0, 0, 0], max: [0.1, 0.1, 0.1]}}"));
  Simulation& s = *plan.simulation;
  const double start = 0.05005, stop = 0.15, rate = 1000, dt = 1e-4;
  double previous = 0;
  for (int k = 0; k < 2500; ++k) {
    s.step();
    const double t = s.time();
    SCOPED_TRACE(::testing::Message() << "t = " << t);
    const auto n = static_cast<double>(s.inserted());
    if (t <= start) ASSERT_EQ(n, 0);
    const double owed = rate * std::clamp(t - start, 0.0, stop - start);
    ASSERT_LE(std::abs(n - owed), 1.0 + rate * dt);  // +-1, and the straddling step's 0.1 particle
    if (t - dt > stop + 1e-9) ASSERT_EQ(n, previous);  // a step that began after `stop` adds nothing
    previous = n;
  }
  EXPECT_NEAR(static_cast<double>(s.inserted()), rate * (stop - start), 1.0);
  EXPECT_EQ(s.particles().owned(), s.inserted());
}

// A full region: a touching simple cubic lattice (spacing 2 r) (10 x 10 x 5 sites) fills the insertion box at t = 0, so no free spot
// exists (every point of the box is within sqrt(3)/2 spacing < 2 r of a site). Everything falls under gravity;
// the top of the box has room once the lattice has dropped by sqrt(2) r (t = 17 ms) and is empty at t = 45 ms.
// The inserter must wait without inserting or overlapping, keep what it owes, and place the backlog as soon as
// there is room: the count is back on 2000 t (+-1) by t = 60 ms, in steps that add several particles at once
// (2000 / s is 0.2 per step; measured: up to 4). Particles leave through a delete box 2 cm below.
TEST(ReferenceRateInsertion, FullRegionWaitsThenCatchesUpWithoutOverlaps) {
  RunPlan plan = test::planFromYaml("ref_rate_full", rateCase(
      "{type: lattice, species: [a], radius: 1 mm, spacing: 2 mm, region: {min: [0.04, 0.04, 0], max: [0.06, 0.06, 0.01]}},"
      "{type: rate_box, species: [a], radius: 1 mm, rate: 2000, region: {min: [0.04, 0.04, 0], max: [0.06, 0.06, 0.01]}}",
      "boundaries: [{type: delete_box, region: {min: [-1, -1, -1], max: [1, 1, -0.02]}}]\n", "-9.81"));
  Simulation& s = *plan.simulation;
  const auto& p = s.particles();
  ASSERT_EQ(p.owned(), 500u);
  std::set<std::uint64_t> seen(p.id.begin(), p.id.begin() + 500);
  std::size_t mostInOneStep = 0, before = 0;
  for (int k = 0; k < 1000; ++k) {
    s.step();
    const double t = s.time();
    SCOPED_TRACE(::testing::Message() << "t = " << t);
    if (t <= 0.01) ASSERT_EQ(s.inserted(), 0u) << "the box is full";
    if (t >= 0.06) ASSERT_LE(std::abs(static_cast<double>(s.inserted()) - 2000 * t), 1.0) << "the backlog is placed";
    mostInOneStep = std::max(mostInOneStep, s.inserted() - before);
    before = s.inserted();
    // A new particle overlaps nothing where it is placed (insertion comes after the step's drift).
    for (std::size_t i = 0; i < p.owned(); ++i) {
      if (seen.count(p.id[i])) continue;
      seen.insert(p.id[i]);
      for (std::size_t j = 0; j < p.owned(); ++j)
        if (j != i) ASSERT_GE((p.position[i] - p.position[j]).norm(), p.radius[i] + p.radius[j]) << "new particle " << p.id[i];
    }
  }
  EXPECT_GE(mostInOneStep, 2u) << "the owed particles come faster than the rate when room appears";
  EXPECT_GT(s.removed(), 0u);
  EXPECT_EQ(p.owned(), 500 + s.inserted() - s.removed());
}
