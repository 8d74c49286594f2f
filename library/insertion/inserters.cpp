// Initial insertion: one particle, a lattice, or random positions without overlap in a box.
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>
#include <sstream>
#include <unordered_map>

#include "core/diagnostics.hpp"
#include "core/text.hpp"
#include "engine/build_context.hpp"
#include "insertion/inserter.hpp"
#include "insertion/centre_sampler.hpp"
#include "insertion/mixture.hpp"
#include "insertion/size_distribution.hpp"
#include "io/binary_stream.hpp"
#include "regions/region.hpp"
#include "regions/region_key.hpp"
#include "registry/factory.hpp"

namespace dpm {
namespace {

// Random trials per particle: more only makes a placement that cannot succeed take hours (check must answer).
constexpr double kMostAttempts = 1e6;

void commonKeys(Spec& s) {
  Mixture::declare(s);
  s.vector("velocity", Dimension::Velocity(), "initial velocity of every particle").byDefault("0 0 0");
  s.real("random_velocity", Dimension::Velocity(),
         "adds to each velocity component a uniform random value in [-a, a] (before the run: then removes the mean)")
      .byDefault("0")
      .in(Range::nonNegative());
}

// What every multi-particle inserter shares: species mixture, size distributions, velocities.
struct Common {
  Mixture mixture;
  Vec3 velocity;
  double randomVelocity;
  SourceLocation where;

  Common(const Params& p, BuildContext& context)
      : mixture(p, context), velocity(p.vector("velocity")), randomVelocity(p.real("random_velocity")), where(p.where) {}

  Vec3 randomPart(std::mt19937_64& rng) const {
    if (randomVelocity <= 0) return Vec3::Zero();
    std::uniform_real_distribution<double> u(-randomVelocity, randomVelocity);
    const double x = u(rng), y = u(rng), z = u(rng);
    return {x, y, z};
  }

  // Gives particles [first, end) their velocities: the mean velocity plus a zero-mean random part.
  void assignVelocities(ParticleStore& particles, std::size_t first, std::mt19937_64& rng) const {
    const std::size_t n = particles.owned() - first;
    if (n == 0) return;
    Vec3 mean = Vec3::Zero();
    for (std::size_t i = first; i < particles.owned(); ++i) {
      particles.velocity[i] = randomPart(rng);
      mean += particles.velocity[i];
    }
    mean /= static_cast<double>(n);
    for (std::size_t i = first; i < particles.owned(); ++i)
      particles.velocity[i] += velocity - (n > 1 ? mean : Vec3::Zero());
  }
};

// The separation of two points, across periodic faces by the nearest image.
Vec3 separation(const Vec3& a, const Vec3& b, const Topology& topology, const Box& domain) {
  Vec3 d = a - b;
  const Vec3 period = domain.size();
  for (int ax = 0; ax < 3; ++ax)
    if (topology.periodic[static_cast<std::size_t>(ax)]) d[ax] -= period[ax] * std::round(d[ax] / period[ax]);
  return d;
}

// Random close packing of equal spheres; random sequential placement jams lower still (about 0.38).
constexpr double kRandomCloseFraction = 0.64;

// A hash grid of the particles already placed, so that a trial position is checked against its neighbourhood
// only (the random placement inserters). Cells are at least as wide as the largest diameter; across a periodic
// axis they wrap round (a whole number of cells fills the period).
class PlacedParticles {
 public:
  PlacedParticles(const ParticleStore& particles, double largestRadius, const Topology& topology, const Box& domain)
      : particles_(particles), topology_(topology), domain_(domain) {
    for (std::size_t i = 0; i < particles.owned(); ++i) largestRadius = std::max(largestRadius, particles.radius[i]);
    for (int a = 0; a < 3; ++a) {
      const bool periodic = topology.periodic[static_cast<std::size_t>(a)];
      cells_[a] = periodic ? std::max(1LL, static_cast<long long>(std::floor(domain.size()[a] / (2 * largestRadius)))) : 0;
      width_[a] = periodic ? domain.size()[a] / static_cast<double>(cells_[a]) : 2 * largestRadius;
    }
    for (std::size_t i = 0; i < particles.owned(); ++i) add(i);
  }
  // Whether a sphere of radius r at x overlaps none of the particles (none larger than the grid was made for).
  bool isFree(const Vec3& x, double r) const {
    const long long ci = cellOf(x, 0), cj = cellOf(x, 1), ck = cellOf(x, 2);
    for (long long i = ci - 1; i <= ci + 1; ++i)
      for (long long j = cj - 1; j <= cj + 1; ++j)
        for (long long k = ck - 1; k <= ck + 1; ++k) {
          const auto it = grid_.find(key(i, j, k));
          if (it == grid_.end()) continue;
          for (std::size_t q : it->second)
            if (separation(x, particles_.position[q], topology_, domain_).norm() < r + particles_.radius[q]) return false;
        }
    return true;
  }
  void add(std::size_t i) {
    const Vec3& x = particles_.position[i];
    grid_[key(cellOf(x, 0), cellOf(x, 1), cellOf(x, 2))].push_back(i);
  }

 private:
  long long wrap(long long i, int a) const { return cells_[a] ? ((i % cells_[a]) + cells_[a]) % cells_[a] : i; }
  long long cellOf(const Vec3& x, int a) const {
    return wrap(static_cast<long long>(std::floor((x[a] - domain_.min[a]) / width_[a])), a);
  }
  long long key(long long i, long long j, long long k) const {
    return (wrap(i, 0) * 73856093LL) ^ (wrap(j, 1) * 19349663LL) ^ (wrap(k, 2) * 83492791LL);
  }
  const ParticleStore& particles_;
  Topology topology_;
  Box domain_;
  long long cells_[3];
  double width_[3];
  std::unordered_map<long long, std::vector<std::size_t>> grid_;
};

// Particles start inside the domain (it bounds the neighbour search and, across periodic axes, is the period).
// A relative tolerance lets a region equal to the domain pass despite round-off in unit conversion.
bool insideDomain(const Vec3& x, const Box& domain) {
  const double tolerance = 1e-9 * domain.size().maxCoeff();
  return ((x.array() >= domain.min.array() - tolerance) && (x.array() <= domain.max.array() + tolerance)).all();
}

std::string describePoint(const Vec3& x) {
  return "[" + formatNumber(x.x()) + ", " + formatNumber(x.y()) + ", " + formatNumber(x.z()) + "]";
}

std::string describeBox(const Box& b) { return describePoint(b.min) + " to " + describePoint(b.max) + " m"; }

// The insertion region, whose bounds must lie inside the domain.
std::unique_ptr<Region> requireRegionInDomain(const Params& p, BuildContext& context) {
  auto region = makeRegion(p.section("region"), context);
  const Box bounds = region->bounds();
  if (!insideDomain(bounds.min, context.domain) || !insideDomain(bounds.max, context.domain))
    throw CaseError(p.whereOf("region"), std::string(region->asBox() ? "the region " : "the region's bounding box ") +
                                             describeBox(bounds) + " reaches outside the domain " +
                                             describeBox(context.domain) +
                                             ": particles must start inside the domain; shrink the region or enlarge "
                                             "'simulation.domain'" +
                                             (region->asBox() ? "" : " (or intersect the region with a box inside it)"));
  return region;
}

class SingleParticle final : public Inserter {
 public:
  SingleParticle(const Params& p, BuildContext& context)
      : species_(context.speciesIndex(p, "species")), position_(p.vector("position")), velocity_(p.vector("velocity")),
        angularVelocity_(p.vector("angular_velocity")), radius_(p.real("radius")), where_(p.whereOf("position")) {
    if (!insideDomain(position_, context.domain))
      throw CaseError(where_, "the particle's centre " + describePoint(position_) + " m lies outside the domain " +
                                  describeBox(context.domain) +
                                  "; move it or enlarge 'simulation.domain'");
  }
  PlannedParticles planned() const override { return {1, where_, "one particle", std::nullopt, {}}; }
  void insert(ParticleStore& particles, BuildContext& context) override {
    const auto i = particles.addOwned(position_, velocity_, radius_, context.species[species_].density, species_);
    particles.angularVelocity[i] = angularVelocity_;
  }

 private:
  int species_;
  Vec3 position_, velocity_, angularVelocity_;
  double radius_;
  SourceLocation where_;
};

class LatticeInserter final : public Inserter {
 public:
  LatticeInserter(const Params& p, BuildContext& context)
      : common_(p, context), region_(requireRegionInDomain(p, context)), box_(region_->asBox()),
        bounds_(region_->bounds()), spacing_(p.real("spacing")), fcc_(p.string("arrangement") == "fcc"),
        spacingWhere_(p.whereOf("spacing")) {
    if (spacing_ < 2 * common_.mixture.largestRadius())
      throw CaseError(p.whereOf("spacing"), "lattice spacing " + formatNumber(spacing_) +
                                                " m is smaller than the largest particle diameter " +
                                                formatNumber(2 * common_.mixture.largestRadius()) + " m: the particles would overlap");
  }

  // Counted in floating point: a spacing far too fine for the region must give a huge number, not an overflow.
  // For a region other than a box, the sites of its bounds: an estimate from above.
  PlannedParticles planned() const override {
    double sites = static_cast<double>(basis().size());
    for (int a = 0; a < 3; ++a) sites *= cellsAlong(a);
    return {sites, spacingWhere_, "lattice sites", std::nullopt, {}};
  }

  void insert(ParticleStore& particles, BuildContext& context) override {
    const std::size_t first = particles.owned();
    const std::vector<Vec3> sites = basis();
    // The resource guard has refused any lattice with more sites than memory holds, so the counts fit.
    const auto count = [&](int a) { return static_cast<long long>(cellsAlong(a)); };
    for (long long k = 0; k < count(2); ++k)
      for (long long j = 0; j < count(1); ++j)
        for (long long i = 0; i < count(0); ++i)
          for (const auto& b : sites) {
            const Vec3 x = bounds_.min + cell() * (Vec3(double(i), double(j), double(k)) + b);
            if (!box_ && !hasRoom(x)) continue;
            const auto drawn = common_.mixture.draw(context.rng, Mixture::Order::SpeciesFirst);
            particles.addOwned(x, Vec3::Zero(), drawn.radius, common_.mixture.density(drawn.kind),
                               common_.mixture.species(drawn.kind));
          }
    if (particles.owned() == first)
      throw CaseError(common_.where, box_ ? "the lattice region is smaller than one lattice cell: no particle was inserted"
                                          : "no lattice site of the region has room for a whole particle of the largest "
                                            "radius: no particle was inserted");
    common_.assignVelocities(particles, first, context.rng);
  }

 private:
  // FCC: cubic cells of side spacing*sqrt(2) with four sites each; the nearest-neighbour distance is `spacing`.
  double cell() const { return fcc_ ? spacing_ * std::sqrt(2.0) : spacing_; }
  std::vector<Vec3> basis() const {
    if (fcc_) return {Vec3(0.25, 0.25, 0.25), Vec3(0.75, 0.75, 0.25), Vec3(0.75, 0.25, 0.75), Vec3(0.25, 0.75, 0.75)};
    return {Vec3(0.5, 0.5, 0.5)};
  }
  double cellsAlong(int axis) const { return std::floor(bounds_.size()[axis] / cell() + 1e-9); }
  // In a region other than a box, a site of its bounds' lattice is kept when a particle of the largest radius
  // there would lie wholly inside: which sites are filled does not depend on the radii drawn.
  bool hasRoom(const Vec3& x) const { return region_->signedDistance(x) <= -common_.mixture.largestRadius(); }

  Common common_;
  std::unique_ptr<Region> region_;
  std::optional<Box> box_;  // the region, when it is a box: every site is kept, as before regions
  Box bounds_;
  double spacing_;
  bool fcc_;
  SourceLocation spacingWhere_;
};

class RandomBoxInserter final : public Inserter {
 public:
  RandomBoxInserter(const Params& p, BuildContext& context)
      : common_(p, context), region_(requireRegionInDomain(p, context)),
        centres_(*region_, context.topology, common_.mixture.largestRadius()), count_(p.integer("count")),
        attempts_(p.integer("max_attempts")), countWhere_(p.whereOf("count")) {
    // Random placement without overlap jams long before the densest packings: refuse up front what cannot
    // fit rather than trying count x max_attempts times. The smallest radius bounds the solid volume from below.
    const double smallest = common_.mixture.smallestRadius();
    const double solid = static_cast<double>(count_) * 4.0 / 3.0 * std::numbers::pi * smallest * smallest * smallest;
    const double volume = region_->volume().value;
    if (solid > kRandomCloseFraction * volume)
      throw CaseError(countWhere_, formatNumber(static_cast<double>(count_)) + " particles of radius at least " +
                                       formatNumber(smallest) + " m fill " + formatNumber(100 * solid / volume) +
                                       "% of the region, more than random packing reaches (" +
                                       formatNumber(100 * kRandomCloseFraction) +
                                       "%); lower 'count' or enlarge the region");
  }
  PlannedParticles planned() const override { return {static_cast<double>(count_), countWhere_, "'count'", std::nullopt, {}}; }

  void insert(ParticleStore& particles, BuildContext& context) override {
    const std::size_t first = particles.owned();
    PlacedParticles placed(particles, common_.mixture.largestRadius(), context.topology, context.domain);
    for (long long n = 0; n < count_; ++n) {
      const auto [kind, r] = common_.mixture.draw(context.rng, Mixture::Order::RadiusFirst);
      bool done = false;
      for (long long attempt = 0; attempt < attempts_ && !done; ++attempt) {
        const auto x = centres_.draw(r, context.rng);
        if (!x || !placed.isFree(*x, r)) continue;
        placed.add(particles.addOwned(*x, Vec3::Zero(), r, common_.mixture.density(kind), common_.mixture.species(kind)));
        done = true;
      }
      if (!done)
        throw CaseError(common_.where, "could place only " + std::to_string(n) + " of " + std::to_string(count_) +
                                           " particles without overlap after " + std::to_string(attempts_) +
                                           " attempts each; enlarge the region, lower 'count' or raise 'max_attempts'");
    }
    common_.assignVelocities(particles, first, context.rng);
  }

 private:
  Common common_;
  std::unique_ptr<Region> region_;
  CentreSampler centres_;
  long long count_, attempts_;
  SourceLocation countWhere_;
};

// Insertion during the run: particles appear at random free positions in a box at a rate (number or mass
// per second, a muParser expression of t). What could not be placed in a step (no room) is owed and tried
// again in the next steps.
class RateBoxInserter final : public Inserter {
 public:
  RateBoxInserter(const Params& p, BuildContext& context)
      : common_(p, context), region_(requireRegionInDomain(p, context)),
        centres_(*region_, context.topology, common_.mixture.largestRadius()), massRate_(p.has("mass_rate")),
        rate_(massRate_ ? p.function("mass_rate") : p.function("rate")), start_(p.real("start")),
        stop_(p.has("stop") ? p.real("stop") : context.endTime), attempts_(p.integer("max_attempts")),
        topology_(context.topology), domain_(context.domain), endTime_(context.endTime),
        rateWhere_(p.whereOf(massRate_ ? "mass_rate" : "rate")), mostOwed_(mostOwed()) {}

  // The rate integrated over the insertion window (midpoint rule); a mass rate is divided by the mean mass
  // of a particle, from radii and species drawn with a fixed seed (the case's random stream is not touched).
  PlannedParticles planned() const override {
    const double begin = start_, end = std::min(stop_, endTime_);
    double total = 0;
    constexpr int kSamples = 1000;
    if (end > begin)
      for (int k = 0; k < kSamples; ++k)
        total += std::max(0.0, rate_(begin + (k + 0.5) * (end - begin) / kSamples)) * (end - begin) / kSamples;
    if (massRate_) {
      std::mt19937_64 rng(1);
      double mass = 0;
      for (int k = 0; k < kSamples; ++k) {
        const auto [kind, r] = common_.mixture.draw(rng, Mixture::Order::RadiusFirst);
        mass += common_.mixture.density(kind) * 4.0 / 3.0 * std::numbers::pi * r * r * r / kSamples;
      }
      total /= mass;
    }
    total = std::isnan(total) ? std::numeric_limits<double>::infinity() : total;
    return {total, rateWhere_, "rate x duration", std::min(total, regionCapacity()), "the region's capacity"};
  }

  void insert(ParticleStore&, BuildContext&) override {}
  bool actsDuringRun() const override { return true; }
  double largestRadius() const override { return common_.mixture.largestRadius(); }
  double smallestRadius() const override { return common_.mixture.smallestRadius(); }
  std::vector<int> runTimeSpecies() const override { return common_.mixture.allSpecies(); }

  std::size_t duringRun(ParticleStore& particles, double t, double dt, std::mt19937_64& rng) override {
    if (t + dt <= start_ || t >= stop_) return 0;
    // What is owed never exceeds what the region can hold: a huge rate fills the region, it does not build up
    // a debt that later steps (with an outflow emptying the region) would pay without end.
    owed_ = std::min(owed_ + std::max(0.0, rate_(t + 0.5 * dt)) * dt, mostOwed_);
    std::size_t added = 0;
    FreeSpotSearch search{particles, std::nullopt, 0};
    for (;;) {
      if (nextRadius_ < 0) {
        const auto drawn = common_.mixture.draw(rng, Mixture::Order::RadiusFirst);
        nextRadius_ = drawn.radius;
        nextKind_ = drawn.kind;
      }
      const double density = common_.mixture.density(nextKind_);
      const double need = massRate_ ? density * 4.0 / 3.0 * std::numbers::pi * std::pow(nextRadius_, 3) : 1.0;
      if (owed_ < need) break;
      Vec3 x;
      if (!findFreeSpot(search, nextRadius_, rng, x)) break;  // full for now
      const std::size_t i = particles.addOwned(x, common_.velocity + common_.randomPart(rng), nextRadius_, density,
                                               common_.mixture.species(nextKind_));
      if (search.grid) search.grid->add(i);
      owed_ -= need;
      nextRadius_ = -1;
      ++added;
    }
    return added;
  }

  void saveState(BinaryWriter& out) const override {
    out.put(owed_);
    out.put(nextRadius_);
    out.put<std::uint64_t>(nextKind_);
  }
  void restoreState(BinaryReader& in) override {
    owed_ = in.get<double>();
    nextRadius_ = in.get<double>();
    nextKind_ = in.getCount(common_.mixture.kinds() - 1, "species in the next particle's index");
    if (!std::isfinite(owed_) || !std::isfinite(nextRadius_)) in.fail("the rate inserter's state is not finite");
  }

 private:
  // One step's search for free spots. A trial costs O(N) by brute force; the cell grid costs O(N) to build and
  // O(1) a trial. A steady pour places a few particles a step, so the first trials of a step are brute force and
  // the grid is built only once a step has made kBruteForceTrials of them (a region filling up). Both say the
  // same for every trial, so the particles placed do not depend on which one answered.
  static constexpr long long kBruteForceTrials = 32;
  struct FreeSpotSearch {
    const ParticleStore& particles;
    std::optional<PlacedParticles> grid;
    long long trials;
  };
  bool isFree(FreeSpotSearch& search, const Vec3& x, double r) const {
    if (!search.grid && ++search.trials > kBruteForceTrials)
      search.grid.emplace(search.particles, common_.mixture.largestRadius(), topology_, domain_);
    if (search.grid) return search.grid->isFree(x, r);
    const ParticleStore& p = search.particles;
    for (std::size_t q = 0; q < p.owned(); ++q)
      if (separation(x, p.position[q], topology_, domain_).norm() < r + p.radius[q]) return false;
    return true;
  }
  bool findFreeSpot(FreeSpotSearch& search, double r, std::mt19937_64& rng, Vec3& x) const {
    for (long long attempt = 0; attempt < attempts_; ++attempt) {
      const auto trial = centres_.draw(r, rng);
      if (!trial || !isFree(search, *trial, r)) continue;
      x = *trial;
      return true;
    }
    return false;
  }
  // Random close packing of the smallest particles in the region: more can never be placed at once.
  double regionCapacity() const {
    return kRandomCloseFraction * region_->volume().value /
           (4.0 / 3.0 * std::numbers::pi * std::pow(common_.mixture.smallestRadius(), 3));
  }
  // The most the inserter may owe: the region's capacity and one, in particles, or in kg for a mass rate (with
  // the heaviest particle).
  double mostOwed() const {
    if (!massRate_) return regionCapacity() + 1;
    const double heaviest = common_.mixture.largestDensity();
    return (regionCapacity() + 1) * heaviest * 4.0 / 3.0 * std::numbers::pi * std::pow(common_.mixture.largestRadius(), 3);
  }

  Common common_;
  std::unique_ptr<Region> region_;
  CentreSampler centres_;
  bool massRate_;
  TimeFunction rate_;
  double start_, stop_;
  long long attempts_;
  Topology topology_;
  Box domain_;
  double endTime_;
  SourceLocation rateWhere_;
  double mostOwed_;  // mostOwed(), fixed by the case
  double owed_ = 0;
  double nextRadius_ = -1;
  std::size_t nextKind_ = 0;
};

}  // namespace

void registerInserters(Catalog& catalog) {
  catalog.kind("insertion", "a way of creating particles before the first step");
  {
    Spec s("particle", "one particle at a given position");
    s.reference("species", "species", "material of the particle");
    s.vector("position", Dimension::Length(), "centre of the particle");
    s.real("radius", Dimension::Length(), "radius of the particle").in(Range::positive());
    s.vector("velocity", Dimension::Velocity(), "initial velocity").byDefault("0 0 0");
    s.vector("angular_velocity", Dimension::AngularVelocity(), "initial angular velocity").byDefault("0 0 0");
    Factory<Inserter>::add(catalog, "insertion", std::move(s), [](const Params& p, BuildContext& c) {
      return std::make_unique<SingleParticle>(p, c);
    });
  }
  {
    Spec s("lattice", "particles on a simple cubic or FCC lattice filling a box");
    commonKeys(s);
    regionKey(s, "region",
              "the region to fill: a box, or any region (then the sites of its bounding box where a particle of "
              "the largest radius lies wholly inside)");
    s.real("spacing", Dimension::Length(), "nearest-neighbour distance of lattice sites").in(Range::positive());
    s.choice("arrangement", {"simple_cubic", "fcc"}, "lattice type").byDefault("simple_cubic");
    Factory<Inserter>::add(catalog, "insertion", std::move(s), [](const Params& p, BuildContext& c) {
      return std::make_unique<LatticeInserter>(p, c);
    });
  }
  {
    Spec s("random_box", "a number of particles at random positions in a box, without overlap");
    commonKeys(s);
    regionKey(s, "region", "where the particles are placed, wholly inside (a box: except across periodic faces)");
    s.integer("count", "number of particles").in(Range::atLeast(1));
    s.integer("max_attempts", "random trials per particle before giving up").byDefault("1000").in(Range::closed(1, kMostAttempts));
    Factory<Inserter>::add(catalog, "insertion", std::move(s), [](const Params& p, BuildContext& c) {
      return std::make_unique<RandomBoxInserter>(p, c);
    });
  }
  {
    Spec s("rate_box", "particles inserted during the run at random free positions in a box, at a rate");
    commonKeys(s);
    regionKey(s, "region", "where the particles appear, wholly inside (a box: except across periodic faces)");
    s.function("rate", Dimension::Rate(), "particles per second (or give 'mass_rate')").optional().in(Range::nonNegative());
    s.function("mass_rate", Dimension::Mass() * Dimension::Time().pow(-1), "kilograms per second (instead of 'rate')")
        .optional()
        .in(Range::nonNegative());
    s.real("start", Dimension::Time(), "when insertion starts").byDefault("0").in(Range::nonNegative());
    s.real("stop", Dimension::Time(), "when insertion stops (default: the end of the run)").optional().in(Range::positive());
    s.integer("max_attempts", "random trials per particle and step before waiting for room").byDefault("100").in(Range::closed(1, kMostAttempts));
    Factory<Inserter>::add(catalog, "insertion", std::move(s), [](const Params& p, BuildContext& c) {
      if (p.has("rate") == p.has("mass_rate"))
        throw CaseError(p.where, "give either 'rate' (particles per second) or 'mass_rate' (kg per second)");
      return std::make_unique<RateBoxInserter>(p, c);
    });
  }
}

}  // namespace dpm
