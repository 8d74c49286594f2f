#include "insertion/mixture.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "core/diagnostics.hpp"
#include "core/text.hpp"
#include "engine/build_context.hpp"
#include "registry/factory.hpp"

namespace dpm {
namespace {

// Volume fractions must add up to 1: a list that adds up to 0.7 is a mistake, not a ratio.
constexpr double kFractionSumTolerance = 1e-9;

}  // namespace

void Mixture::declare(Spec& s) {
  s.references("species", "species", "material(s) of the inserted particles; several make a mixture");
  s.reals("fractions", Dimension::none(),
          "share of each species: by number, relative weights (default: equal); by volume, fractions adding up "
          "to 1 (default: equal)")
      .optional()
      .in(Range::nonNegative());
  s.choice("fractions_by", {"number", "volume"},
           "whether 'fractions' count particles or solid volume (volume: the number fractions follow from each "
           "species' mean particle volume, E[r^3] of its size distribution)")
      .byDefault("number");
  s.component("radius", "size_distribution", "particle radius of every species (a number, or a size distribution; or give 'radii')")
      .optional()
      .shorthand("constant", "value");
  s.componentList("radii", "size_distribution", "one particle radius (a number or a size distribution) per species, instead of 'radius'")
      .shorthand("constant", "value");
}

Mixture::Mixture(const Params& p, BuildContext& context) {
  for (const auto& name : p.strings("species")) {
    species_.push_back(context.species.index(name));
    densities_.push_back(context.species[species_.back()].density);
  }
  const std::size_t n = species_.size();
  const ParamsList& perSpecies = p.list("radii");
  if (p.has("radius") == !perSpecies.empty())
    throw CaseError(p.where, "give either 'radius' (one size distribution for every species) or 'radii' (one per species)");
  if (p.has("radius")) {
    radii_.push_back(Factory<SizeDistribution>::make(p.section("radius"), context));
  } else {
    if (perSpecies.size() != n)
      throw CaseError(p.whereOf("radii"), "'radii' must have one entry per species (" + std::to_string(n) + "), got " +
                                              std::to_string(perSpecies.size()));
    for (const auto& item : perSpecies) radii_.push_back(Factory<SizeDistribution>::make(item, context));
  }

  const bool byVolume = p.string("fractions_by") == "volume";
  std::vector<double> given(n, byVolume ? 1.0 / static_cast<double>(n) : 1.0);
  if (p.has("fractions")) {
    given = p.reals("fractions");
    if (given.size() != n)
      throw CaseError(p.whereOf("fractions"), "'fractions' must have one entry per species (" + std::to_string(n) + ")");
    const double sum = std::accumulate(given.begin(), given.end(), 0.0);
    if (!(sum > 0)) throw CaseError(p.whereOf("fractions"), "'fractions' must not all be zero");
    if (byVolume && std::abs(sum - 1) > kFractionSumTolerance)
      throw CaseError(p.whereOf("fractions"), "'fractions' by volume must add up to 1 (within " +
                                                  formatNumber(kFractionSumTolerance) + "), got " + formatNumber(sum));
  }
  // By volume: species k takes a share phi_k of the solid volume, so its number is proportional to
  // phi_k / E[r^3]_k (the density does not enter: volume, not mass).
  std::vector<double> weights = given;
  if (byVolume)
    for (std::size_t k = 0; k < n; ++k) weights[k] = given[k] / sizes(k).meanRadiusCubed();
  const double total = std::accumulate(weights.begin(), weights.end(), 0.0);
  for (double w : weights) numberFractions_.push_back(w / total);
  pick_ = std::discrete_distribution<int>(weights.begin(), weights.end());
}

// One species draws no random number, so that a single-species scene does not depend on the mixture.
std::size_t Mixture::pickKind(std::mt19937_64& rng) const {
  return species_.size() == 1 ? 0 : static_cast<std::size_t>(pick_(rng));
}

Mixture::Drawn Mixture::draw(std::mt19937_64& rng, Order order) const {
  if (radii_.size() == 1 && order == Order::RadiusFirst) {
    const double r = radii_[0]->sample(rng);
    return {pickKind(rng), r};
  }
  const std::size_t kind = pickKind(rng);
  return {kind, sizes(kind).sample(rng)};
}

double Mixture::largestRadius() const {
  double r = 0;
  for (const auto& d : radii_) r = std::max(r, d->largest());
  return r;
}

double Mixture::smallestRadius() const {
  double r = INFINITY;
  for (const auto& d : radii_) r = std::min(r, d->smallest());
  return r;
}

double Mixture::largestDensity() const { return *std::max_element(densities_.begin(), densities_.end()); }

}  // namespace dpm
