// Insertion 'rough_base'. The bed is generated, not settled: random sequential placement on the surface
// without overlap (a disordered monolayer; it jams at a coverage of about 0.547 of the area, Feder 1980, so it
// has holes: lay the bed on a wall), or a square or hexagonal lattice of one or more layers (dense; a
// hexagonal layer at spacing 2r covers 0.9069). Each particle touches the surface (its centre one radius off
// it, plus the optional jitter along the normal), on the side the flow is.
#include <cmath>
#include <optional>
#include <numbers>
#include <random>
#include <unordered_map>

#include "core/diagnostics.hpp"
#include "core/text.hpp"
#include "engine/build_context.hpp"
#include "insertion/inserter.hpp"
#include "insertion/rough_base.hpp"
#include "insertion/size_distribution.hpp"
#include "registry/factory.hpp"

namespace dpm {
namespace {

constexpr double kPi = std::numbers::pi;

// Two unit vectors spanning the plane normal to n.
std::pair<Vec3, Vec3> planeAxes(const Vec3& n) {
  const Vec3 helper = std::abs(n.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY();
  const Vec3 u = n.cross(helper).normalized();
  return {u, n.cross(u)};
}

// Where the bed lies: surface coordinates (a, b) -> the centre of a particle of radius r touching the
// surface there, and the ranges of (a, b) that cover the part of the surface inside the domain.
class BedSurface {
 public:
  virtual ~BedSurface() = default;
  virtual Vec3 centre(double a, double b, double r, double layerOffset) const = 0;
  virtual Vec3 normalAt(const Vec3& x) const = 0;  // towards the flow
  virtual std::array<double, 4> ranges() const = 0;  // a from, a to, b from, b to
  virtual bool accepts(const Vec3& /*x*/) const { return true; }
  virtual double areaFactor(double /*r*/) const { return 1; }  // dA = areaFactor da db
  virtual bool aPeriodic() const { return false; }  // a wraps around (the angle of a cylinder)
  virtual double curvatureRadius() const { return 0; }  // 0 for a plane
};

class PlaneBed final : public BedSurface {
 public:
  PlaneBed(const Vec3& point, const Vec3& normal, const Box& domain) : point_(point), n_(normal.normalized()) {
    std::tie(u_, w_) = planeAxes(n_);
    ranges_ = {1e300, -1e300, 1e300, -1e300};
    for (int corner = 0; corner < 8; ++corner) {
      const Vec3 c((corner & 1) ? domain.max.x() : domain.min.x(), (corner & 2) ? domain.max.y() : domain.min.y(),
                   (corner & 4) ? domain.max.z() : domain.min.z());
      const double a = (c - point_).dot(u_), b = (c - point_).dot(w_);
      ranges_ = {std::min(ranges_[0], a), std::max(ranges_[1], a), std::min(ranges_[2], b), std::max(ranges_[3], b)};
    }
  }
  // Only the ring between two radii about the plane's point (a shear cell's bottom).
  void ring(double inner, double outer) { ring_ = true, inner_ = inner, outer_ = outer; }
  Vec3 centre(double a, double b, double r, double layerOffset) const override {
    return point_ + a * u_ + b * w_ + (r + layerOffset) * n_;
  }
  std::array<double, 4> ranges() const override { return ranges_; }
  Vec3 normalAt(const Vec3&) const override { return n_; }
  bool accepts(const Vec3& x) const override {
    if (!ring_) return true;
    Vec3 d = x - point_;
    d -= d.dot(n_) * n_;
    const double rho = d.norm();
    return rho >= inner_ && rho <= outer_;
  }

 private:
  Vec3 point_, n_, u_, w_;
  std::array<double, 4> ranges_{};
  bool ring_ = false;
  double inner_ = 0, outer_ = 0;
};

// The inside of a cylinder: a = angle, b = position along the axis.
class CylinderBed final : public BedSurface {
 public:
  CylinderBed(const Vec3& point, const Vec3& axis, double radius, const Box& domain)
      : point_(point), d_(axis.normalized()), radius_(radius) {
    std::tie(u_, w_) = planeAxes(d_);
    double lo = 1e300, hi = -1e300;
    for (int corner = 0; corner < 8; ++corner) {
      const Vec3 c((corner & 1) ? domain.max.x() : domain.min.x(), (corner & 2) ? domain.max.y() : domain.min.y(),
                   (corner & 4) ? domain.max.z() : domain.min.z());
      lo = std::min(lo, (c - point_).dot(d_)), hi = std::max(hi, (c - point_).dot(d_));
    }
    ranges_ = {0, 2 * kPi, lo, hi};
  }
  Vec3 centre(double a, double b, double r, double layerOffset) const override {
    return point_ + b * d_ + (radius_ - r - layerOffset) * (std::cos(a) * u_ + std::sin(a) * w_);
  }
  std::array<double, 4> ranges() const override { return ranges_; }
  double areaFactor(double r) const override { return radius_ - r; }  // arc length per radian at the centres
  Vec3 normalAt(const Vec3& x) const override {  // towards the axis
    Vec3 d = x - point_;
    d -= d.dot(d_) * d_;
    return -d.normalized();
  }
  bool aPeriodic() const override { return true; }
  double curvatureRadius() const override { return radius_; }

 private:
  Vec3 point_, d_, u_, w_;
  double radius_;
  std::array<double, 4> ranges_{};
};

class RoughBase final : public Inserter {
 public:
  RoughBase(const Params& p, BuildContext& context)
      : species_(context.speciesIndex(p, "species")), density_(context.species[species_].density),
        radius_(Factory<SizeDistribution>::make(p.section("radius"), context)), arrangement_(p.string("arrangement")),
        layers_(p.integer("layers")), coverage_(p.real("coverage")), jitter_(p.real("jitter")),
        attempts_(p.integer("max_attempts")),
        domain_(context.domain), where_(p.where) {
    surface_ = Factory<BedSurface>::make(p.section("surface"), context);
    if (const double r = surface_->curvatureRadius(); r > 0 && !(r > 2 * radius_->largest()))
      throw CaseError(p.section("surface").whereOf("radius"),
                      "the cylinder's radius must be larger than the bed's particle diameter");
    spacing_ = p.has("spacing") ? p.real("spacing") : 2 * radius_->largest();
    if (arrangement_ != "random" && spacing_ < 2 * radius_->largest() * (1 - 1e-12))
      throw CaseError(p.whereOf("spacing"), "the lattice spacing " + formatNumber(spacing_) +
                                                " m is smaller than the particles' largest diameter");
    if (arrangement_ == "random" && layers_ != 1)
      throw CaseError(p.whereOf("layers"), "a random bed has one layer; stack layers with 'square' or 'hexagonal'");
  }

  PlannedParticles planned() const override {
    const auto [a0, a1, b0, b1] = surface_->ranges();
    const double r = radius_->smallest(), area = (a1 - a0) * (b1 - b0) * surface_->areaFactor(r);
    const double perLayer = arrangement_ == "random" ? coverage_ * area / (kPi * r * r) : area / (spacing_ * spacing_) * 2;
    return {perLayer * static_cast<double>(layers_) + 1, where_, "bed area over particle area", std::nullopt, {}};
  }

  void insert(ParticleStore& particles, BuildContext& context) override {
    const std::size_t first = particles.owned();
    if (arrangement_ == "random")
      randomBed(particles, context.rng);
    else
      latticeBed(particles, context.rng);
    if (particles.owned() == first)
      throw CaseError(where_, "the bed's surface does not cross the domain: no particle was placed");
  }

 private:
  // The centre at surface coordinates (a, b), moved along the normal by the jitter; nullopt outside the bed.
  std::optional<Vec3> site(double a, double b, double r, double offset, std::mt19937_64& rng) const {
    Vec3 x = surface_->centre(a, b, r, offset);
    if (jitter_ > 0) x += std::normal_distribution<double>(0, jitter_ * r)(rng) * surface_->normalAt(x);
    if (!domain_.contains(x) || !surface_->accepts(x)) return std::nullopt;
    return x;
  }
  void add(ParticleStore& particles, double a, double b, double r, double offset, std::mt19937_64& rng) {
    if (const auto x = site(a, b, r, offset, rng)) particles.addOwned(*x, Vec3::Zero(), r, density_, species_);
  }

  // Random sequential placement: uniform draws on the surface within the domain, each particle kept where it
  // overlaps none placed before (checked in a hash grid of cells one largest diameter wide). As many as the
  // coverage asks of the bed's area, which is measured from the draws themselves.
  void randomBed(ParticleStore& particles, std::mt19937_64& rng) {
    const auto [a0, a1, b0, b1] = surface_->ranges();
    std::uniform_real_distribution<double> ua(a0, a1), ub(b0, b1);
    const double rMax = radius_->largest(), cell = 2 * rMax;
    // The bed's area: the part of the coordinate ranges the domain (and ring) keep, and the mean r^2.
    constexpr int kSamples = 20000;
    int kept = 0;
    double meanSquare = 0;
    for (int k = 0; k < kSamples; ++k) {
      kept += site(ua(rng), ub(rng), rMax, 0, rng).has_value();
      const double r = radius_->sample(rng);
      meanSquare += r * r / kSamples;
    }
    const double area = (a1 - a0) * (b1 - b0) * surface_->areaFactor(rMax) * kept / kSamples;
    const auto target = static_cast<long long>(std::llround(coverage_ * area / (kPi * meanSquare)));
    std::unordered_map<std::uint64_t, std::vector<std::pair<Vec3, double>>> grid;
    auto key = [cell](const Vec3& x, int dx, int dy, int dz) {
      const auto c = [cell](double v, int d) { return static_cast<std::uint64_t>(std::floor(v / cell) + d + (1 << 20)) & 0x1FFFFF; };
      return c(x.x(), dx) << 42 | c(x.y(), dy) << 21 | c(x.z(), dz);
    };
    auto isFree = [&](const Vec3& x, double r) {
      for (int dx = -1; dx <= 1; ++dx)
        for (int dy = -1; dy <= 1; ++dy)
          for (int dz = -1; dz <= 1; ++dz)
            if (const auto found = grid.find(key(x, dx, dy, dz)); found != grid.end())
              for (const auto& [y, s] : found->second)
                if ((x - y).squaredNorm() < (r + s) * (r + s)) return false;
      return true;
    };
    for (long long n = 0; n < target; ++n) {
      const double r = radius_->sample(rng);
      bool placed = false;
      for (long long attempt = 0; attempt < attempts_ && !placed; ++attempt) {
        const auto x = site(ua(rng), ub(rng), r, 0, rng);
        if (!x || !isFree(*x, r)) continue;
        grid[key(*x, 0, 0, 0)].emplace_back(*x, r);
        particles.addOwned(*x, Vec3::Zero(), r, density_, species_);
        placed = true;
      }
      if (!placed)
        throw CaseError(where_, "the random bed jammed after " + std::to_string(n) + " of " + std::to_string(target) +
                                    " particles (coverage " + formatNumber(coverage_ * static_cast<double>(n) / static_cast<double>(target)) +
                                    " of the asked " + formatNumber(coverage_) + ", " + std::to_string(attempts_) +
                                    " attempts each): random sequential placement jams near 0.547; lower 'coverage', "
                                    "raise 'max_attempts', or use a lattice arrangement");
    }
  }

  // Rows along a, spaced by `spacing` along b; hexagonal rows are sqrt(3)/2 apart and shifted by half a
  // spacing, and layers of it stack in the hollows of the one below (close packed).
  void latticeBed(ParticleStore& particles, std::mt19937_64& rng) {
    const auto [a0, a1, b0, b1] = surface_->ranges();
    const bool hex = arrangement_ == "hexagonal";
    const double rowStep = hex ? spacing_ * std::sqrt(3.0) / 2 : spacing_;
    const double layerStep = hex ? spacing_ * std::sqrt(2.0 / 3.0) : spacing_;
    const double r0 = radius_->largest();
    for (long long layer = 0; layer < layers_; ++layer) {
      const double layerShiftA = hex && layer % 2 ? 0.5 * spacing_ : 0;
      const double layerShiftB = hex && layer % 2 ? rowStep / 3 : 0;
      long long row = 0;
      for (double b = b0 + 0.5 * rowStep + layerShiftB; b < b1; b += rowStep, ++row) {
        const double shift = (hex && row % 2 ? 0.5 * spacing_ : 0) + layerShiftA;
        // Along a cylinder's circumference a whole number of sites, so that the ring closes.
        const double metric = surface_->areaFactor(r0 + static_cast<double>(layer) * layerStep);
        const double length = (a1 - a0) * metric;
        const long long sites = surface_->aPeriodic() ? static_cast<long long>(std::floor(length / spacing_))
                                                      : static_cast<long long>(std::ceil(length / spacing_));
        const double step = surface_->aPeriodic() ? (a1 - a0) / static_cast<double>(sites) : spacing_ / metric;
        for (long long k = 0; k < sites; ++k) {
          const double a = a0 + (static_cast<double>(k) + 0.5) * step + shift / metric;
          if (!surface_->aPeriodic() && a >= a1) break;
          add(particles, a, b, radius_->sample(rng), static_cast<double>(layer) * layerStep, rng);
        }
      }
    }
  }

  int species_;
  double density_;
  std::unique_ptr<SizeDistribution> radius_;
  std::unique_ptr<BedSurface> surface_;
  std::string arrangement_;
  long long layers_;
  double coverage_, jitter_;
  long long attempts_;
  double spacing_ = 0;
  Box domain_;
  SourceLocation where_;
};

}  // namespace

void registerRoughBase(Catalog& catalog) {
  catalog.kind("bed_surface", "the surface a rough_base bed lies on");
  {
    Spec s("plane", "the bed lies on this plane, on the side its normal points to (clipped to the domain)");
    s.vector("point", Dimension::Length(), "a point of the plane (the ring's centre)");
    s.vector("normal", Dimension::none(), "normal, pointing to where the flow is");
    s.reals("ring", Dimension::Length(), "[inner, outer]: only the ring between these radii about 'point' (a shear "
                                         "cell's bottom)")
        .optional()
        .count(2)
        .in(Range::nonNegative());
    Factory<BedSurface>::add(catalog, "bed_surface", std::move(s), [](const Params& p, BuildContext& c) {
      if (!(p.vector("normal").norm() > 0)) throw CaseError(p.whereOf("normal"), "the plane's normal must not be zero");
      auto bed = std::make_unique<PlaneBed>(p.vector("point"), p.vector("normal"), c.domain);
      if (p.has("ring")) {
        const auto& radii = p.reals("ring");
        if (!(radii[1] > radii[0])) throw CaseError(p.whereOf("ring"), "'ring' is [inner, outer] with outer > inner");
        bed->ring(radii[0], radii[1]);
      }
      return bed;
    });
  }
  {
    Spec s("cylinder", "the bed lines the inside of this cylinder (a rough drum), clipped to the domain along it");
    s.vector("point", Dimension::Length(), "a point of the axis");
    s.vector("axis", Dimension::none(), "the axis direction");
    s.real("radius", Dimension::Length(), "the cylinder's radius; the particles touch it from inside")
        .in(Range::positive());
    Factory<BedSurface>::add(catalog, "bed_surface", std::move(s), [](const Params& p, BuildContext& c) {
      if (!(p.vector("axis").norm() > 0)) throw CaseError(p.whereOf("axis"), "the cylinder's axis must not be zero");
      return std::make_unique<CylinderBed>(p.vector("point"), p.vector("axis"), p.real("radius"), c.domain);
    });
  }
  Spec s("rough_base",
         "a bed of particles on a surface, for rough bases and walls: random or on a lattice, on a plane (or an "
         "annulus of it) or inside a cylinder; its species must be held (motions), since a bed does not settle");
  s.reference("species", "species", "material of the bed's particles (held: give it a motion)");
  s.component("radius", "size_distribution", "particle radius (a number, or a size distribution)")
      .shorthand("constant", "value");
  s.component("surface", "bed_surface", "where the bed lies: a plane (or a ring of it), or inside a cylinder");
  s.choice("arrangement", {"random", "square", "hexagonal"},
           "random centres (overlapping each other), or a square or hexagonal lattice")
      .byDefault("random");
  s.real("coverage", Dimension::none(),
         "random bed: the fraction of the area the particles' cross-sections cover (random sequential placement "
         "jams near 0.547)")
      .byDefault("0.5")
      .in(Range::positive());
  s.integer("max_attempts", "random bed: draws per particle before the bed counts as jammed").byDefault("1000")
      .in(Range::positive());
  s.real("spacing", Dimension::Length(), "lattice bed: distance between neighbouring sites (default: the largest "
                                         "diameter)")
      .optional()
      .in(Range::positive());
  s.integer("layers", "lattice bed: number of layers").byDefault("1").in(Range::positive());
  s.real("jitter", Dimension::none(), "random displacement of each centre along the surface's normal, standard "
                                      "deviation as a fraction of its radius (a random bed may then overlap a little)")
      .byDefault("0")
      .in(Range::nonNegative());
  Factory<Inserter>::add(catalog, "insertion", std::move(s),
                         [](const Params& p, BuildContext& c) { return std::make_unique<RoughBase>(p, c); });
}

}  // namespace dpm
