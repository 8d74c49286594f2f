// Initial insertion: one particle, a lattice, or random positions without overlap in a box.
#include <cmath>
#include <sstream>
#include <unordered_map>

#include "core/diagnostics.hpp"
#include "core/text.hpp"
#include "engine/build_context.hpp"
#include "insertion/inserter.hpp"
#include "insertion/size_distribution.hpp"
#include "registry/factory.hpp"

namespace dpm {
namespace {

Spec boxSpec() {
  Spec s("box", "an axis-aligned box");
  s.vector("min", Dimension::Length(), "lower corner");
  s.vector("max", Dimension::Length(), "upper corner");
  return s;
}

Box readBox(const Params& p) {
  const Params& b = p.section("region");
  if ((b.vector("max").array() <= b.vector("min").array()).any())
    throw CaseError(b.whereOf("max"), "'max' of the region must be above 'min' in every axis");
  return {b.vector("min"), b.vector("max")};
}

void commonKeys(Spec& s) {
  s.reference("species", "species", "material of the inserted particles");
  s.component("radius", "size_distribution", "particle radius (a number, or a size distribution)")
      .shorthand("constant", "value");
  s.vector("velocity", Dimension::Velocity(), "initial velocity of every particle").byDefault("0 0 0");
  s.real("random_velocity", Dimension::Velocity(),
         "adds to each velocity component a uniform random value in [-a, a], then removes the mean")
      .byDefault("0")
      .in(Range::nonNegative());
}

// What every multi-particle inserter shares: species, size distribution, velocities.
struct Common {
  int species;
  double density;
  std::unique_ptr<SizeDistribution> radius;
  Vec3 velocity;
  double randomVelocity;
  SourceLocation where;

  Common(const Params& p, BuildContext& context)
      : species(context.speciesIndex(p, "species")), density(context.species[species].density),
        radius(Factory<SizeDistribution>::make(p.section("radius"), context)), velocity(p.vector("velocity")),
        randomVelocity(p.real("random_velocity")), where(p.where) {}

  // Gives particles [first, end) their velocities: the mean velocity plus a zero-mean random part.
  void assignVelocities(ParticleStore& particles, std::size_t first, std::mt19937_64& rng) const {
    const std::size_t n = particles.owned() - first;
    if (n == 0) return;
    std::uniform_real_distribution<double> u(-randomVelocity, randomVelocity);
    Vec3 mean = Vec3::Zero();
    for (std::size_t i = first; i < particles.owned(); ++i) {
      particles.velocity[i] = randomVelocity > 0 ? Vec3(u(rng), u(rng), u(rng)) : Vec3::Zero();
      mean += particles.velocity[i];
    }
    mean /= static_cast<double>(n);
    for (std::size_t i = first; i < particles.owned(); ++i)
      particles.velocity[i] += velocity - (n > 1 ? mean : Vec3::Zero());
  }
};

class SingleParticle final : public Inserter {
 public:
  SingleParticle(const Params& p, BuildContext& context)
      : species_(context.speciesIndex(p, "species")), position_(p.vector("position")), velocity_(p.vector("velocity")),
        angularVelocity_(p.vector("angular_velocity")), radius_(p.real("radius")) {}
  void insert(ParticleStore& particles, BuildContext& context) override {
    const auto i = particles.addOwned(position_, velocity_, radius_, context.species[species_].density, species_);
    particles.angularVelocity[i] = angularVelocity_;
  }

 private:
  int species_;
  Vec3 position_, velocity_, angularVelocity_;
  double radius_;
};

class LatticeInserter final : public Inserter {
 public:
  LatticeInserter(const Params& p, BuildContext& context)
      : common_(p, context), region_(readBox(p)), spacing_(p.real("spacing")), fcc_(p.string("arrangement") == "fcc") {
    if (spacing_ < 2 * common_.radius->largest())
      throw CaseError(p.whereOf("spacing"), "lattice spacing " + formatNumber(spacing_) +
                                                " m is smaller than the largest particle diameter " +
                                                formatNumber(2 * common_.radius->largest()) + " m: the particles would overlap");
  }

  void insert(ParticleStore& particles, BuildContext& context) override {
    const std::size_t first = particles.owned();
    // FCC: cubic cells of side spacing*sqrt(2) with four sites each; the nearest-neighbour distance is `spacing`.
    const double cell = fcc_ ? spacing_ * std::sqrt(2.0) : spacing_;
    std::vector<Vec3> basis = {Vec3(0.5, 0.5, 0.5)};
    if (fcc_) basis = {Vec3(0.25, 0.25, 0.25), Vec3(0.75, 0.75, 0.25), Vec3(0.75, 0.25, 0.75), Vec3(0.25, 0.75, 0.75)};
    const Vec3 size = region_.size();
    const auto count = [&](int a) { return static_cast<int>(std::floor(size[a] / cell + 1e-9)); };
    for (int k = 0; k < count(2); ++k)
      for (int j = 0; j < count(1); ++j)
        for (int i = 0; i < count(0); ++i)
          for (const auto& b : basis) {
            const Vec3 x = region_.min + cell * (Vec3(i, j, k) + b);
            particles.addOwned(x, Vec3::Zero(), common_.radius->sample(context.rng), common_.density, common_.species);
          }
    if (particles.owned() == first)
      throw CaseError(common_.where, "the lattice region is smaller than one lattice cell: no particle was inserted");
    common_.assignVelocities(particles, first, context.rng);
  }

 private:
  Common common_;
  Box region_;
  double spacing_;
  bool fcc_;
};

class RandomBoxInserter final : public Inserter {
 public:
  RandomBoxInserter(const Params& p, BuildContext& context)
      : common_(p, context), region_(readBox(p)), count_(p.integer("count")), attempts_(p.integer("max_attempts")) {}

  void insert(ParticleStore& particles, BuildContext& context) override {
    const std::size_t first = particles.owned();
    double largest = common_.radius->largest();
    for (std::size_t i = 0; i < particles.owned(); ++i) largest = std::max(largest, particles.radius[i]);
    const double cell = 2 * largest;
    // A hash grid of everything already placed, so each trial checks only its neighbourhood.
    std::unordered_map<long long, std::vector<std::size_t>> grid;
    auto cellOf = [&](const Vec3& x, int a) { return static_cast<long long>(std::floor(x[a] / cell)); };
    auto key = [](long long i, long long j, long long k) { return (i * 73856093LL) ^ (j * 19349663LL) ^ (k * 83492791LL); };
    for (std::size_t i = 0; i < particles.owned(); ++i)
      grid[key(cellOf(particles.position[i], 0), cellOf(particles.position[i], 1), cellOf(particles.position[i], 2))]
          .push_back(i);
    const Vec3 period = context.domain.size();
    auto separation = [&](const Vec3& a, const Vec3& b) {
      Vec3 d = a - b;
      for (int ax = 0; ax < 3; ++ax)
        if (context.topology.periodic[static_cast<std::size_t>(ax)]) d[ax] -= period[ax] * std::round(d[ax] / period[ax]);
      return d.norm();
    };
    for (long long n = 0; n < count_; ++n) {
      const double r = common_.radius->sample(context.rng);
      bool placed = false;
      for (long long attempt = 0; attempt < attempts_ && !placed; ++attempt) {
        Vec3 x;
        for (int a = 0; a < 3; ++a) {
          const bool periodic = context.topology.periodic[static_cast<std::size_t>(a)];
          const double lo = region_.min[a] + (periodic ? 0 : r), hi = region_.max[a] - (periodic ? 0 : r);
          x[a] = lo < hi ? std::uniform_real_distribution<double>(lo, hi)(context.rng) : 0.5 * (lo + hi);
        }
        bool free = true;
        const long long ci = cellOf(x, 0), cj = cellOf(x, 1), ck = cellOf(x, 2);
        for (long long i = ci - 1; i <= ci + 1 && free; ++i)
          for (long long j = cj - 1; j <= cj + 1 && free; ++j)
            for (long long k = ck - 1; k <= ck + 1 && free; ++k) {
              const auto it = grid.find(key(i, j, k));
              if (it == grid.end()) continue;
              for (std::size_t q : it->second)
                if (separation(x, particles.position[q]) < r + particles.radius[q]) {
                  free = false;
                  break;
                }
            }
        // Periodic images can be far away in cell coordinates; check them exhaustively (rare: near faces only).
        if (free && (context.topology.periodic[0] || context.topology.periodic[1] || context.topology.periodic[2])) {
          for (std::size_t q = 0; q < particles.owned() && free; ++q)
            if (separation(x, particles.position[q]) < r + particles.radius[q]) free = false;
        }
        if (!free) continue;
        const auto i = particles.addOwned(x, Vec3::Zero(), r, common_.density, common_.species);
        grid[key(ci, cj, ck)].push_back(i);
        placed = true;
      }
      if (!placed)
        throw CaseError(common_.where, "could place only " + std::to_string(n) + " of " + std::to_string(count_) +
                                           " particles without overlap after " + std::to_string(attempts_) +
                                           " attempts each; enlarge the region, lower 'count' or raise 'max_attempts'");
    }
    common_.assignVelocities(particles, first, context.rng);
  }

 private:
  Common common_;
  Box region_;
  long long count_, attempts_;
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
    s.section("region", boxSpec(), "the box to fill");
    s.real("spacing", Dimension::Length(), "nearest-neighbour distance of lattice sites").in(Range::positive());
    s.choice("arrangement", {"simple_cubic", "fcc"}, "lattice type").byDefault("simple_cubic");
    Factory<Inserter>::add(catalog, "insertion", std::move(s), [](const Params& p, BuildContext& c) {
      return std::make_unique<LatticeInserter>(p, c);
    });
  }
  {
    Spec s("random_box", "a number of particles at random positions in a box, without overlap");
    commonKeys(s);
    s.section("region", boxSpec(), "the box the particles are placed in (entirely, except across periodic faces)");
    s.integer("count", "number of particles").in(Range::atLeast(1));
    s.integer("max_attempts", "random trials per particle before giving up").byDefault("1000").in(Range::atLeast(1));
    Factory<Inserter>::add(catalog, "insertion", std::move(s), [](const Params& p, BuildContext& c) {
      return std::make_unique<RandomBoxInserter>(p, c);
    });
  }
}

}  // namespace dpm
