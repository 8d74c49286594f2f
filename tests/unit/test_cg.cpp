// Coarse-graining (library/cg) against analytic identities: the kernels' normalisation, gradient and line
// integral; conservation of mass and momentum on a grid; the fully averaged fields against their closed forms
// (M / V, the virial sum); Galilean invariance of the kinetic stress; species groups summing to the whole; the
// stress in a static column against the weight it carries; the velocity gradient of a simple shear.
// Every reference value is computed here from its definition (never from another dpmapp output); each
// tolerance says where it comes from. The measured errors are recorded as test properties
// (--gtest_output=xml:FILE shows them).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "cg/cg_accumulator.hpp"
#include "cg/cg_fields.hpp"
#include "cg/cg_grid.hpp"
#include "cg/cg_kernel.hpp"
#include "cg/cg_settings.hpp"
#include "cg/cg_snapshot.hpp"
#include "cg_synthetic_snapshots.hpp"

using namespace dpm;
using dpm::test::addPairContact;
using dpm::test::addParticle;
using dpm::test::addWallContact;
using dpm::test::normalVector;

namespace {

constexpr double kPi = std::numbers::pi;
constexpr CgKernelType kAllKernels[] = {CgKernelType::Gaussian, CgKernelType::Lucy, CgKernelType::Heaviside};

const char* nameOf(CgKernelType t) {
  return t == CgKernelType::Gaussian ? "gaussian" : t == CgKernelType::Lucy ? "lucy" : "heaviside";
}

// A kernel of the given width; the Gaussian cut at 3 widths (the stage's default), the others at their width.
CgKernel kernelOf(CgKernelType t, double width, int dims) {
  return CgKernel(t, width, t == CgKernelType::Gaussian ? 3 * width : width, dims);
}

// Records a measured error as a test property (in the XML report), for the record of how much margin is left.
void recordError(const std::string& key, double error) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3e", error);
  testing::Test::RecordProperty(key, text);
}

// --- Synthetic snapshots -------------------------------------------------------------------------------------

Vec3 uniformIn(std::mt19937& rng, const Vec3& lo, const Vec3& hi) {
  std::uniform_real_distribution<double> u(0, 1);
  Vec3 x;
  for (int a = 0; a < 3; ++a) x[a] = lo[a] + u(rng) * (hi[a] - lo[a]);
  return x;
}

// --- Coarse-graining one snapshot, as CgAccumulator does with one sample -------------------------------------

std::vector<CgSum> sumsOfFields(const std::vector<std::string>& names) {
  std::vector<CgSum> sums;
  for (const auto& n : names) {
    const CgFieldInfo* f = findCgField(n);
    if (f) sums.insert(sums.end(), f->sums.begin(), f->sums.end());
  }
  return sums;
}

struct CgResult {
  CgLayout layout;
  std::vector<double> sums;  // points x stride, divided by the averaged extent
  long points;
  int speciesCount;
  std::vector<double> field(const std::string& name) const {
    const CgFieldInfo* f = findCgField(name);
    if (!f) {
      ADD_FAILURE() << "no field " << name;
      return {};
    }
    return deriveCgField(*f, sums, layout, points, speciesCount);
  }
};

CgResult coarseGrain(const CgSnapshot& snap, const CgGroup& group, const CgGrid& grid, const CgKernel& kernel,
                     const std::vector<std::string>& fields, int speciesCount = 1) {
  CgResult r{CgLayout(sumsOfFields(fields), speciesCount), {}, grid.points(), speciesCount};
  r.sums.assign(static_cast<std::size_t>(grid.points() * r.layout.stride()), 0.0);
  accumulateCg(snap, group, grid, kernel, r.layout, r.sums);
  for (double& v : r.sums) v /= grid.averagedExtent();  // what CgAccumulator::closeFrame does with one sample
  return r;
}

CgGroup groupOf(std::vector<char> hasSpecies) { return CgGroup{"", std::move(hasSpecies)}; }

double maxAbs(const std::vector<double>& v) {
  double m = 0;
  for (double x : v) m = std::max(m, std::abs(x));
  return m;
}

// --- Quadrature references ------------------------------------------------------------------------------------

// The D-dimensional measure of the sphere of radius r: 2, 2 pi r, 4 pi r^2.
double shellMeasure(double r, int dims) { return dims == 1 ? 2.0 : dims == 2 ? 2 * kPi * r : 4 * kPi * r * r; }

// The integral over s in [0, 1] of value(|p + s b|^2) by the composite midpoint rule, on pieces split where the
// segment enters and leaves the support (the truncated Gaussian and the Heaviside jump there) and at its closest
// approach to the centre (where |p + s b| has a kink when the segment passes through it): on each piece the
// integrand is smooth and the midpoint rule's error is (h^2 / 24) max|f''| per unit length, with h = piece / n.
double referenceLineIntegral(const CgKernel& k, const double* p, const double* b, int n = 100000) {
  double pp = 0, pb = 0, bb = 0;
  for (int a = 0; a < k.dims(); ++a) pp += p[a] * p[a], pb += p[a] * b[a], bb += b[a] * b[a];
  std::vector<double> cuts = {0.0, 1.0, -pb / bb};
  const double disc = pb * pb - bb * (pp - k.cutoff() * k.cutoff());  // |p + s b|^2 = c^2
  if (disc > 0)
    for (double sign : {-1.0, 1.0}) cuts.push_back((-pb + sign * std::sqrt(disc)) / bb);
  std::vector<double> inside;
  for (double s : cuts)
    if (s >= 0 && s <= 1) inside.push_back(s);
  std::sort(inside.begin(), inside.end());
  double sum = 0;
  for (std::size_t i = 0; i + 1 < inside.size(); ++i) {
    const double lo = inside[i], h = (inside[i + 1] - lo) / n;
    if (h <= 0) continue;
    for (int q = 0; q < n; ++q) {
      const double s = lo + (q + 0.5) * h;
      double r2 = 0;
      for (int a = 0; a < k.dims(); ++a) r2 += (p[a] + s * b[a]) * (p[a] + s * b[a]);
      sum += h * k.value(r2);
    }
  }
  return sum;
}

// The 1D kernels' cumulative integrals Phi(t) = int_{-inf}^t phi, in closed form.
// Lucy: phi = (5 / 4c)(1 - 6u^2 + 8u^3 - 3u^4), u = |t| / c, whose integral from 0 is (5/4)(u - 2u^3 + 2u^4 - 3u^5/5).
// Gaussian cut at c, shifted to be continuous there: phi = N (exp(-t^2 / 2w^2) - E), E = exp(-c^2 / 2w^2),
// N = 1 / (sqrt(2 pi) w erf(c / sqrt(2) w) - 2 c E), whose integral from 0 is N (sqrt(pi/2) w erf(t / sqrt(2) w) - E t).
double cumulative1d(const CgKernel& k, double t) {
  const double c = k.cutoff();
  if (t <= -c) return 0;
  if (t >= c) return 1;
  const double sign = t < 0 ? -1 : 1;
  if (k.type() == CgKernelType::Lucy) {
    const double u = std::abs(t) / c;
    return 0.5 + sign * 1.25 * (u - 2 * u * u * u + 2 * u * u * u * u - 0.6 * u * u * u * u * u);
  }
  const double w = k.width(), s = std::sqrt(2.0) * w, e = std::exp(-c * c / (2 * w * w));
  const double n = 1 / (std::sqrt(2 * std::numbers::pi) * w * std::erf(c / s) - 2 * c * e);
  return 0.5 + sign * n * (std::sqrt(std::numbers::pi / 2) * w * std::erf(std::abs(t) / s) - e * std::abs(t));
}

}  // namespace

// ===================================================================================================== kernels

// Each kernel integrates to one over its support in D = 1, 2, 3 dimensions: the radial integral of phi(r) times
// the sphere's measure (2, 2 pi r, 4 pi r^2), by the midpoint rule with 200,000 intervals on [0, c]. The
// integrand is smooth on [0, c] (the Gaussian's jump is at the end of the interval, which the midpoint rule
// never evaluates), so the quadrature error is (h^2 / 24) int |f''| ~ 1e-11: tolerance 1e-9.
TEST(CgKernel, IntegratesToOneOverItsSupport) {
  double worst = 0;
  for (CgKernelType t : kAllKernels)
    for (int dims = 1; dims <= 3; ++dims) {
      const CgKernel k = kernelOf(t, 0.7, dims);
      const double c = k.cutoff();
      const int n = 200000;
      const double h = c / n;
      double sum = 0;
      for (int i = 0; i < n; ++i) {
        const double r = (i + 0.5) * h;
        sum += h * k.value(r * r) * shellMeasure(r, dims);
      }
      EXPECT_NEAR(sum, 1.0, 1e-9) << nameOf(t) << " in " << dims << "D";
      worst = std::max(worst, std::abs(sum - 1));
      // Nothing beyond the support; the Gaussian's support is its cut-off.
      EXPECT_EQ(k.value(c * c * (1 + 1e-12)), 0.0) << nameOf(t) << " in " << dims << "D";
      EXPECT_DOUBLE_EQ(c, t == CgKernelType::Gaussian ? 2.1 : 0.7);
    }
  recordError("max_abs_error", worst);
  // With no resolved direction the kernel is the constant 1 (the field is then divided by the volume).
  EXPECT_EQ(kernelOf(CgKernelType::Lucy, 0.7, 0).value(123.0), 1.0);
}

// gradientOverR(r^2) * r is dphi/dr: against a central difference of value() with step h = 1e-6 c, whose
// truncation error (h^2 / 6) |phi'''| is ~1e-12 phi(0)/c and whose round-off is ~eps phi(0) / h ~ 2e-10 phi(0)/c:
// tolerance 1e-7 phi(0) / c, the scale of the derivative. Radii from 0.05c to 0.95c (the central difference
// would straddle the Gaussian's jump at c).
TEST(CgKernel, GradientMatchesFiniteDifferenceOfValue) {
  double worst = 0;
  for (CgKernelType t : {CgKernelType::Gaussian, CgKernelType::Lucy})
    for (int dims = 1; dims <= 3; ++dims) {
      const CgKernel k = kernelOf(t, 0.7, dims);
      ASSERT_TRUE(k.hasGradient());
      const double c = k.cutoff(), h = 1e-6 * c, scale = k.value(0) / c;
      for (double f : {0.05, 0.2, 0.35, 0.5, 0.65, 0.8, 0.95}) {
        const double r = f * c;
        const double fd = (k.value((r + h) * (r + h)) - k.value((r - h) * (r - h))) / (2 * h);
        const double analytic = k.gradientOverR(r * r) * r;
        EXPECT_NEAR(analytic, fd, 1e-7 * scale) << nameOf(t) << " in " << dims << "D at r = " << f << " c";
        worst = std::max(worst, std::abs(analytic - fd) / scale);
      }
      EXPECT_EQ(k.gradientOverR(c * c * 1.01), 0.0);
    }
  EXPECT_FALSE(kernelOf(CgKernelType::Heaviside, 0.7, 3).hasGradient());
  recordError("max_error_over_scale", worst);
}

// lineIntegral(p, b) = int_0^1 phi(|p + s b|) ds, against the composite midpoint rule on the smooth pieces of
// the segment (referenceLineIntegral: 100,000 points per piece, error < 1e-10 phi(0)). Segments through the
// centre, inside, partly outside, crossing the support off the centre, and two that miss it (0 exactly), for every
// kernel in 1, 2, 3 dimensions (the first D components of each 3-vector). Tolerance 1e-8 phi(0), phi(0) being
// the largest value the integral can take: every kernel's line integral is in closed form (Lucy's too, off the
// centre, where a six-point Gauss-Legendre rule once erred by up to 2.3e-6 phi(0) near d = 0.074 c: one of the
// segments passes there).
TEST(CgKernel, LineIntegralMatchesQuadratureAlongSegments) {
  struct Segment {
    const char* what;
    double p[3], b[3];  // in units of the cut-off
    bool misses;
  };
  const Segment segments[] = {
      {"through the centre", {-0.6, -0.24, 0.36}, {1.5, 0.6, -0.9}, false},
      {"inside", {-0.3, 0.2, 0.1}, {0.5, -0.1, 0.2}, false},
      {"partly outside", {0.5, 0.2, -0.1}, {1.2, 0.7, 0.3}, false},
      {"across, off the centre", {-1.4, 0.45, 0.3}, {2.8, -0.2, 0.1}, false},
      {"short, near the edge", {0.1, 0.85, 0.2}, {0.05, 0.1, -0.05}, false},
      {"across, 0.074 c from the centre", {-1.2, 0.074, 0.0}, {2.4, 0.0, 0.0}, false},
      {"outside, moving away", {1.3, 0.9, 0.5}, {0.6, 0.8, 0.2}, true},
      {"on a line through the support, stopping short", {-2.5, 0.1, 0.0}, {1.0, 0.0, 0.0}, true},
  };
  double worst = 0, worstLucy = 0;
  for (CgKernelType t : kAllKernels)
    for (int dims = 1; dims <= 3; ++dims) {
      const CgKernel k = kernelOf(t, 0.7, dims);
      const double c = k.cutoff();
      for (const Segment& seg : segments) {
        double p[3], b[3];
        for (int a = 0; a < 3; ++a) p[a] = seg.p[a] * c, b[a] = seg.b[a] * c;
        const double got = k.lineIntegral(p, b);
        if (seg.misses) {
          EXPECT_EQ(got, 0.0) << nameOf(t) << " in " << dims << "D, " << seg.what;
          continue;
        }
        const double want = referenceLineIntegral(k, p, b);
        EXPECT_GT(want, 0.0);
        double pp = 0, pb = 0, bb = 0;  // the closest approach d^2 = pp - pb^2 / bb
        for (int a = 0; a < dims; ++a) pp += p[a] * p[a], pb += p[a] * b[a], bb += b[a] * b[a];
        const bool offCentre = t == CgKernelType::Lucy && pp - pb * pb / bb > 1e-20 * c * c;
        EXPECT_NEAR(got, want, 1e-8 * k.value(0))
            << nameOf(t) << " in " << dims << "D, " << seg.what;
        double& w = offCentre ? worstLucy : worst;
        w = std::max(w, std::abs(got - want) / k.value(0));
      }
      // A segment of zero length is the kernel at its point.
      const double p[3] = {0.3 * c, 0.2 * c, 0.1 * c}, zero[3] = {0, 0, 0};
      double r2 = 0;
      for (int a = 0; a < dims; ++a) r2 += p[a] * p[a];
      EXPECT_DOUBLE_EQ(k.lineIntegral(p, zero), k.value(r2));
    }
  recordError("max_error_over_phi0", worst);
  recordError("lucy_off_centre_max_error_over_phi0", worstLucy);
}

// ================================================================================================ conservation

namespace {

// Particles at pseudo-random places in the periodic box [0, L), a few of them just beyond a periodic face (as
// between neighbour-list rebuilds), with random masses and velocities (a non-zero mean).
CgSnapshot periodicGas(const Vec3& L) {
  std::mt19937 rng(12345);
  std::uniform_real_distribution<double> massOf(0.5, 2.0);
  CgSnapshot s;
  for (int i = 0; i < 30; ++i)
    addParticle(s, 0, 0.01, massOf(rng), uniformIn(rng, Vec3::Zero(), L), Vec3(0.3, -0.2, 0.1) + normalVector(rng, 1));
  addParticle(s, 0, 0.01, 1.3, Vec3(-0.01, 0.5 * L.y(), L.z() + 0.004), Vec3(1, 2, 3));
  addParticle(s, 0, 0.01, 0.7, Vec3(L.x() + 0.007, -0.003, -0.006), Vec3(-2, 0.5, 1));
  addParticle(s, 0, 0.01, 1.1, Vec3(0.5 * L.x(), L.y() + 0.002, 0.5 * L.z()), Vec3(0.4, -1, 2));
  // Contacts between random pairs, the second centre at its nearest periodic image (as a contact across a periodic
  // face sees it): many branches cross a face.
  std::uniform_int_distribution<long> pick(0, static_cast<long>(s.size()) - 1);
  for (int k = 0; k < 20; ++k) {
    const long i = pick(rng), j = (i + 1 + pick(rng) % (static_cast<long>(s.size()) - 1)) % static_cast<long>(s.size());
    const Vec3 ri = s.position[static_cast<std::size_t>(i)];
    Vec3 rj = s.position[static_cast<std::size_t>(j)];
    for (int a = 0; a < 3; ++a) rj[a] -= std::round((rj[a] - ri[a]) / L[a]) * L[a];
    addPairContact(s, i, j, 0.5 * (ri + rj), normalVector(rng, 1));
    s.contacts.back().secondCentre = rj;
  }
  return s;
}

// The sum over the grid of density x cellVolume is the mass, of momentum x cellVolume the momentum, and of
// contact stress x cellVolume the virial sum of l (x) f (each branch's line integral of the kernel integrates to
// one over space): on a periodic grid the kernel's images wrap, and the sum over points is the midpoint rule for
// the integral of each particle's (smooth, C2) Lucy kernel over one period, with spacing h = width / 8.
void expectGridIntegralsConserved(const CgGrid& grid, const CgKernel& kernel, const CgSnapshot& snap, const Vec3& L,
                                  const std::string& label) {
  const CgResult r = coarseGrain(snap, groupOf({1}), grid, kernel, {"density", "momentum", "contact_stress"});
  const auto rho = r.field("density"), j = r.field("momentum"), sigma = r.field("contact_stress");
  double mass = 0, gridMass = 0, scale = 0;
  Vec3 momentum = Vec3::Zero(), gridMomentum = Vec3::Zero();
  for (std::size_t i = 0; i < snap.size(); ++i) {
    mass += snap.mass[i];
    momentum += snap.mass[i] * snap.velocity[i];
    scale += snap.mass[i] * snap.velocity[i].norm();
  }
  for (long k = 0; k < grid.points(); ++k) {
    gridMass += rho[static_cast<std::size_t>(k)] * grid.cellVolume();
    for (int a = 0; a < 3; ++a) gridMomentum[a] += j[static_cast<std::size_t>(3 * k + a)] * grid.cellVolume();
  }
  // Tolerance 1e-4 relative: the midpoint rule on a C2 kernel with h = c / 8 errs by O(h^4) per discontinuous
  // third derivative (measured: a few 1e-6); the momentum relative to sum m |v| (its components may cancel), the
  // stress relative to sum |l| |f|.
  EXPECT_NEAR(gridMass, mass, 1e-4 * mass) << label;
  for (int a = 0; a < 3; ++a) EXPECT_NEAR(gridMomentum[a], momentum[a], 1e-4 * scale) << label << ", component " << a;
  recordError(label + "_mass_rel_error", std::abs(gridMass - mass) / mass);
  recordError(label + "_momentum_rel_error", (gridMomentum - momentum).cwiseAbs().maxCoeff() / scale);

  Eigen::Matrix3d virial = Eigen::Matrix3d::Zero(), gridVirial = Eigen::Matrix3d::Zero();
  double virialScale = 0;
  for (const CgContact& c : snap.contacts) {
    virial += (c.firstCentre - c.secondCentre) * c.force.transpose();
    virialScale += (c.firstCentre - c.secondCentre).norm() * c.force.norm();
  }
  for (long k = 0; k < grid.points(); ++k)
    for (int a = 0; a < 9; ++a)
      gridVirial(a / 3, a % 3) += sigma[static_cast<std::size_t>(9 * k + a)] * grid.cellVolume();
  ASSERT_GT(virialScale, 0.0);
  long crossing = 0;  // branches that cross a periodic face: the second centre is an image outside [0, L)
  for (const CgContact& c : snap.contacts)
    if ((c.secondCentre.array() < 0).any() || (c.secondCentre.array() >= L.array()).any()) ++crossing;
  EXPECT_GE(crossing, 3) << label;
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b)
      EXPECT_NEAR(gridVirial(a, b), virial(a, b), 1e-4 * virialScale) << label << ", stress component " << a << b;
  recordError(label + "_stress_rel_error", (gridVirial - virial).cwiseAbs().maxCoeff() / virialScale);
}

}  // namespace

// Resolved in z only, averaged over x and y (periodic: their coordinates are wrapped into the box).
TEST(CgConservation, MassMomentumAndVirialOnAPeriodicGridResolvedInZ) {
  const Vec3 L(1.0, 0.8, 1.2);
  const double width = 0.2, h = width / 8;
  const CgGrid grid({CgAxis{2, 0, L.z(), std::lround(L.z() / h), true, L.z()}}, Vec3::Zero(), L, {true, true, true},
                    Vec3::Zero(), L);
  EXPECT_DOUBLE_EQ(grid.averagedExtent(), L.x() * L.y());
  EXPECT_DOUBLE_EQ(grid.cellVolume(), L.x() * L.y() * h);
  expectGridIntegralsConserved(grid, kernelOf(CgKernelType::Lucy, width, 1), periodicGas(L), L, "z");
}

// Resolved in x, y and z, each periodic.
TEST(CgConservation, MassMomentumAndVirialOnAPeriodicGridResolvedIn3D) {
  const Vec3 L(1.0, 0.8, 1.2);
  const double width = 0.2, h = width / 8;
  std::vector<CgAxis> axes;
  for (int a = 0; a < 3; ++a) axes.push_back(CgAxis{a, 0, L[a], std::lround(L[a] / h), true, L[a]});
  const CgGrid grid(axes, Vec3::Zero(), L, {true, true, true}, Vec3::Zero(), L);
  EXPECT_EQ(grid.points(), 40L * 32 * 48);
  EXPECT_DOUBLE_EQ(grid.averagedExtent(), 1.0);
  expectGridIntegralsConserved(grid, kernelOf(CgKernelType::Lucy, width, 3), periodicGas(L), L, "xyz");
}

// ============================================================================================ averaged over all

// With no resolved direction the kernel is 1/V: the density is M/V and the contact stress the virial
// sum over contacts of l (x) f / V, with l = r_first - r_second for a pair of the group, and from the group's
// centre to the contact point for a contact with a body outside the group (a wall, a held particle, a particle
// outside the averaged range; with the force on the group's body). Through CgAccumulator with hand-filled
// settings. Sums of a dozen terms: tolerance 1e-12 relative (round-off, ~1e-15).
TEST(CgAveragedEverywhere, DensityIsMassOverVolumeAndStressIsTheVirial) {
  const Vec3 lo(0, 0, 0), hi(0.3, 0.2, 0.5);
  const double volume = 0.3 * 0.2 * 0.5;
  std::mt19937 rng(7);
  CgSnapshot s;
  s.time = 0.5;
  double mass = 0;
  for (int i = 0; i < 8; ++i) {
    const double m = 1e-3 * (1 + 0.1 * i);
    addParticle(s, 0, 0.01, m, uniformIn(rng, lo + Vec3::Constant(0.01), hi - Vec3::Constant(0.01)),
                normalVector(rng, 0.1));
    mass += m;
  }
  const long held = addParticle(s, 0, 0.01, 5e-3, Vec3(0.15, 0.1, 0.49), Vec3::Zero(), true);  // boundary
  const long outside = addParticle(s, 0, 0.01, 7e-3, Vec3(0.35, 0.1, 0.2));  // beyond the averaged range in x

  Eigen::Matrix3d virial = Eigen::Matrix3d::Zero();  // sum of l_a f_b, built contact by contact
  auto force = [&] { return normalVector(rng, 1.0); };
  const std::vector<std::pair<long, long>> pairs = {{0, 1}, {2, 3}, {4, 5}, {1, 6}, {7, 2}};  // within the group
  for (auto [i, j] : pairs) {
    const Vec3 ri = s.position[static_cast<std::size_t>(i)], rj = s.position[static_cast<std::size_t>(j)];
    const Vec3 f = force();
    addPairContact(s, i, j, 0.5 * (ri + rj), f);
    virial += (ri - rj) * f.transpose();
  }
  {  // a wall at z = 0 under particle 3: from its centre to the contact point
    const Vec3 r = s.position[3], point(r.x(), r.y(), 0), f = force();
    addWallContact(s, 3, point, f);
    virial += (r - point) * f.transpose();
  }
  {  // a held particle as `first`: the group's body is `second`, which gets -f
    const Vec3 r = s.position[5], point = 0.5 * (r + s.position[static_cast<std::size_t>(held)]), f = force();
    addPairContact(s, held, 5, point, f);
    virial += (r - point) * (-f).transpose();
  }
  {  // a particle outside the averaged range as `second`: from the first's centre to the contact point
    const Vec3 r = s.position[6], point = 0.5 * (r + s.position[static_cast<std::size_t>(outside)]), f = force();
    addPairContact(s, 6, outside, point, f);
    virial += (r - point) * f.transpose();
  }
  addPairContact(s, held, outside, Vec3(0.3, 0.1, 0.4), force());  // neither in the group: nothing

  CgSettings settings;
  settings.kernel = CgKernelType::Gaussian;
  settings.width = 1;  // what readCgSettings sets with no resolved direction
  settings.bounds = Box{lo, hi};
  settings.periodic = {false, false, false};
  settings.domain = Box{lo, hi};
  settings.hasSpecies = {1};
  settings.speciesNames = {"grain"};
  settings.fields = {"density", "contact_stress"};
  settings.mode = CgTimeMode::Instantaneous;
  settings.start = 0, settings.end = 1;
  CgAccumulator acc(settings);
  ASSERT_TRUE(acc.needsContacts());
  ASSERT_TRUE(acc.wants(s.time));
  const auto frames = acc.add(s);
  ASSERT_EQ(frames.size(), 1u);
  ASSERT_EQ(frames[0].fields.size(), 2u);
  const auto& rho = frames[0].fields[0].values;
  const auto& sigma = frames[0].fields[1].values;
  ASSERT_EQ(rho.size(), 1u);
  ASSERT_EQ(sigma.size(), 9u);
  EXPECT_NEAR(rho[0], mass / volume, 1e-12 * mass / volume);
  recordError("density_rel_error", std::abs(rho[0] - mass / volume) / (mass / volume));
  const double scale = virial.cwiseAbs().maxCoeff() / volume;
  double worst = 0;
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) {
      const double want = virial(a, b) / volume;
      EXPECT_NEAR(sigma[static_cast<std::size_t>(3 * a + b)], want, 1e-12 * scale) << "component " << a << b;
      worst = std::max(worst, std::abs(sigma[static_cast<std::size_t>(3 * a + b)] - want) / scale);
    }
  recordError("stress_rel_error", worst);
}

// ================================================================================================== kinetic

// The kinetic stress sum m v v phi - rho V V is the same with every velocity shifted by a uniform U (it is
// about the local mean velocity), at every point of a grid resolved in x and z. The subtraction loses
// ~(|U| / |v|)^2 ~ 30 times machine precision: tolerance 1e-9 of the largest stress component.
TEST(CgKineticStress, IsUnchangedByAUniformVelocity) {
  const Vec3 lo(0, 0, 0), hi(1.0, 0.5, 1.0), U(1.3, -0.7, 2.1);
  std::mt19937 rng(99);
  CgSnapshot still, moving;
  for (int i = 0; i < 40; ++i) {
    const Vec3 x = uniformIn(rng, lo, hi), v = normalVector(rng, 0.5);
    const double m = 1 + 0.05 * i;
    addParticle(still, 0, 0.01, m, x, v);
    addParticle(moving, 0, 0.01, m, x, v + U);
  }
  const CgGrid grid({CgAxis{0, 0, 1, 25}, CgAxis{2, 0, 1, 25}}, lo, hi);
  const CgKernel kernel = kernelOf(CgKernelType::Gaussian, 0.08, 2);
  const auto a = coarseGrain(still, groupOf({1}), grid, kernel, {"kinetic_stress"}).field("kinetic_stress");
  const auto b = coarseGrain(moving, groupOf({1}), grid, kernel, {"kinetic_stress"}).field("kinetic_stress");
  const double scale = maxAbs(a);
  ASSERT_GT(scale, 0.0);
  double worst = 0;
  for (std::size_t k = 0; k < a.size(); ++k) worst = std::max(worst, std::abs(a[k] - b[k]));
  EXPECT_LE(worst, 1e-9 * scale);
  recordError("max_diff_over_max_stress", worst / scale);
}

// ================================================================================================== species

// The additive fields of two species' groups sum to those of the group of both, at every point: density,
// momentum and contact stress (a contact between the species is split at its contact point, which lies on the
// line of centres, into the two branches centre to contact point, each with the force on its own body; their
// line integrals add up to the one centre to centre). Round-off only: tolerance 1e-10 of the largest value
// (but for Lucy's contact stress in 2D, below).
// The interaction force of the two species (the forces each receives from the other at the contact points)
// sums to zero at every point when the only contacts are between the species.
TEST(CgSpecies, PerSpeciesFieldsSumToTheTotal) {
  const Vec3 lo(0, 0, 0), hi(1, 1, 1);
  std::mt19937 rng(2024);
  CgSnapshot s, crossOnly;
  std::vector<long> of[2];
  for (int i = 0; i < 24; ++i) {
    const int species = i % 2;
    const Vec3 x = uniformIn(rng, lo + Vec3::Constant(0.05), hi - Vec3::Constant(0.05)), v = normalVector(rng, 1);
    of[species].push_back(addParticle(s, species, 0.02, 1 + 0.1 * i, x, v));
    addParticle(crossOnly, species, 0.02, 1 + 0.1 * i, x, v);
  }
  std::uniform_real_distribution<double> along(0.2, 0.8);
  auto contact = [&](CgSnapshot& snap, long i, long j) {
    const Vec3 ri = snap.position[static_cast<std::size_t>(i)], rj = snap.position[static_cast<std::size_t>(j)];
    addPairContact(snap, i, j, ri + along(rng) * (rj - ri), normalVector(rng, 1));
  };
  for (int k = 0; k < 12; ++k) {
    const auto u = static_cast<std::size_t>(k), w = static_cast<std::size_t>((k + 5) % 12);
    contact(s, of[0][u], of[1][w]);     // A with B
    contact(s, of[1][u], of[0][w]);     // B with A
    contact(s, of[0][u], of[0][(u + 1) % 12]);  // A with A
    contact(s, of[1][u], of[1][(u + 3) % 12]);  // B with B
    contact(crossOnly, of[k % 2][u], of[1 - k % 2][w]);  // only between the species, both orders
  }
  for (long i : {of[0][2], of[1][7]}) {  // walls at z = 0
    const Vec3 r = s.position[static_cast<std::size_t>(i)];
    addWallContact(s, i, Vec3(r.x(), r.y(), 0), normalVector(rng, 1));
  }

  // Every kernel's line integral is in closed form: the whole branch and its two halves agree to round-off.
  struct Setting {
    std::string label;
    CgGrid grid;
    CgKernel kernel;
  };
  const Setting settings[] = {
      {"gaussian_xz", CgGrid({CgAxis{0, 0, 1, 20}, CgAxis{2, 0, 1, 20}}, lo, hi),
       kernelOf(CgKernelType::Gaussian, 0.1, 2)},
      {"lucy_z", CgGrid({CgAxis{2, 0, 1, 40}}, lo, hi), kernelOf(CgKernelType::Lucy, 0.2, 1)},
      {"lucy_xz", CgGrid({CgAxis{0, 0, 1, 20}, CgAxis{2, 0, 1, 20}}, lo, hi), kernelOf(CgKernelType::Lucy, 0.2, 2)},
  };
  const std::vector<std::string> names = {"density", "momentum", "contact_stress", "interaction_force"};
  const CgGroup a = groupOf({1, 0}), b = groupOf({0, 1}), both = groupOf({1, 1});
  for (const Setting& setting : settings) {
    const CgGrid& grid = setting.grid;
    const CgKernel& kernel = setting.kernel;
    auto expectSum = [&](const std::vector<double>& fa, const std::vector<double>& fb, const std::vector<double>& total,
                         const std::string& what) {
      const double tolerance = 1e-10;  // round-off
      const double scale = std::max(maxAbs(total), maxAbs(fa));
      ASSERT_GT(scale, 0.0) << setting.label << " " << what;
      double worst = 0;
      for (std::size_t k = 0; k < total.size(); ++k) worst = std::max(worst, std::abs(fa[k] + fb[k] - total[k]));
      EXPECT_LE(worst, tolerance * scale) << setting.label << " " << what;
      recordError(setting.label + "_" + what + "_error_over_max", worst / scale);
    };
    {
      const auto ra = coarseGrain(s, a, grid, kernel, names, 2), rb = coarseGrain(s, b, grid, kernel, names, 2);
      const auto rt = coarseGrain(s, both, grid, kernel, names, 2);
      for (const char* n : {"density", "momentum"}) expectSum(ra.field(n), rb.field(n), rt.field(n), n);
      expectSum(ra.field("contact_stress"), rb.field("contact_stress"), rt.field("contact_stress"), "contact_stress");
      // With walls, the two species' interaction forces add up to the walls' force on the whole.
      expectSum(ra.field("interaction_force"), rb.field("interaction_force"), rt.field("interaction_force"),
                "interaction_force_with_walls");
    }
    {
      const auto ra = coarseGrain(crossOnly, a, grid, kernel, names, 2);
      const auto rb = coarseGrain(crossOnly, b, grid, kernel, names, 2);
      const auto rt = coarseGrain(crossOnly, both, grid, kernel, names, 2);
      EXPECT_EQ(maxAbs(rt.field("interaction_force")), 0.0) << setting.label;  // no body outside the group of both
      const auto ta = ra.field("interaction_force"), tb = rb.field("interaction_force");
      expectSum(ta, tb, std::vector<double>(ta.size(), 0.0), "interaction_force_cross_only");
    }
  }
}

// ==================================================================================================== column

// A static column of N equal spheres (radius R, mass m) on a wall at z = 0 under gravity g = -9.81 z: the
// contact below sphere i carries the weight of the N - i spheres from i up (force m |g| (N - i) up on the upper
// body), so each sphere is in equilibrium. Averaged over x and y (extent A), resolved in z, the contact stress
// sigma_zz(z) = (1/A) int F(zeta) phi(z - zeta) dzeta with F(zeta) = |g| x (mass of the spheres whose centre is
// above zeta), for zeta above the wall: F = m|g| (N H(zeta) - sum_i H(zeta - z_i)), so
// sigma_zz(z) = (m|g| / A) (N Phi(z) - sum_i Phi(z - z_i)), Phi the kernel's cumulative (closed form above).
// Farther than the cut-off from the wall and from every centre, Phi is 0 or 1: sigma_zz = |g| M_above(z) / A.
// The line integrals are in closed form (Gaussian: erf) or exact quadrature (Lucy in 1D: Gauss-Legendre on
// polynomial pieces): round-off only, tolerance 1e-9 relative to the largest stress.
TEST(CgColumn, ContactStressCarriesTheWeightAbove) {
  const int N = 6;
  const double R = 1e-3, m = 4.0 / 3.0 * kPi * R * R * R * 2500, g = 9.81, A = 16 * R * R;
  CgSnapshot s;
  for (int i = 0; i < N; ++i) addParticle(s, 0, R, m, Vec3(0, 0, R + 2 * R * i));
  addWallContact(s, 0, Vec3::Zero(), Vec3(0, 0, m * g * N));
  for (int i = 1; i < N; ++i)
    addPairContact(s, i, i - 1, Vec3(0, 0, 2 * R * i), Vec3(0, 0, m * g * (N - i)));  // on the upper sphere i
  // Each sphere's balance: the contact below, the one above, the weight.
  for (int i = 0; i < N; ++i) {
    double fz = -m * g;
    for (const CgContact& c : s.contacts) fz += c.first == i ? c.force.z() : c.second == i ? -c.force.z() : 0.0;
    ASSERT_NEAR(fz, 0.0, 1e-12 * m * g) << "sphere " << i;
  }

  const CgGrid grid({CgAxis{2, 0, 2 * R * N, 240}}, Vec3(-2 * R, -2 * R, 0), Vec3(2 * R, 2 * R, 2 * R * N));
  ASSERT_DOUBLE_EQ(grid.averagedExtent(), A);
  const CgKernel kernels[] = {kernelOf(CgKernelType::Lucy, 0.6 * R, 1), kernelOf(CgKernelType::Gaussian, 0.2 * R, 1)};
  for (const CgKernel& kernel : kernels) {
    const std::string name = nameOf(kernel.type());
    const auto sigma = coarseGrain(s, groupOf({1}), grid, kernel, {"contact_stress"}).field("contact_stress");
    const double scale = m * g * N / A, c = kernel.cutoff();
    int plateaus = 0;
    double worstStep = 0, worstAll = 0;
    for (long k = 0; k < grid.points(); ++k) {
      const double z = grid.axes()[0].coordinate(k);
      const double zz = sigma[static_cast<std::size_t>(9 * k + 8)];
      // Only zz: the branches and forces are along z.
      for (int comp = 0; comp < 8; ++comp) EXPECT_EQ(sigma[static_cast<std::size_t>(9 * k + comp)], 0.0);
      double smoothed = N * cumulative1d(kernel, z);
      for (int i = 0; i < N; ++i) smoothed -= cumulative1d(kernel, z - s.position[static_cast<std::size_t>(i)].z());
      const double want = m * g * smoothed / A;
      EXPECT_NEAR(zz, want, 1e-9 * scale) << name << " at z = " << z;
      worstAll = std::max(worstAll, std::abs(zz - want) / scale);
      // The plateaus: no step within the kernel's reach.
      bool clear = z > c;
      for (int i = 0; i < N; ++i) clear = clear && std::abs(z - s.position[static_cast<std::size_t>(i)].z()) > c;
      if (!clear) continue;
      ++plateaus;
      double above = 0;
      for (int i = 0; i < N; ++i)
        if (s.position[static_cast<std::size_t>(i)].z() > z) above += m;
      EXPECT_NEAR(zz, g * above / A, 1e-9 * scale) << name << " at z = " << z;
      worstStep = std::max(worstStep, std::abs(zz - g * above / A) / scale);
    }
    EXPECT_GT(plateaus, 50) << name;
    recordError(name + "_plateau_error", worstStep);
    recordError(name + "_smoothed_error", worstAll);
  }
}

// ================================================================================================== gradient

namespace {

// A simple cubic lattice (spacing a) of 4 x 4 x 20 equal particles in a box periodic in x and y, with
// v_x = G z: the coarse-grained velocity gradient L_xz = dV_x/dz should be G and the shear rate G away from the
// lattice's ends in z (farther than the cut-off from them). On the grid resolved in z (average xy), 200 points,
// 10 per lattice period: the interior points sample whole periods evenly.
struct ShearResult {
  double worstL = 0, worstRate = 0, worstOther = 0, meanL = 0;
  int points = 0;
};

ShearResult simpleShear(const CgKernel& kernel) {
  const double a = 1.0, G = 0.5;
  const int nx = 4, nz = 20;
  CgSnapshot s;
  for (int i = 0; i < nx; ++i)
    for (int j = 0; j < nx; ++j)
      for (int k = 0; k < nz; ++k) {
        const Vec3 x((i + 0.5) * a, (j + 0.5) * a, (k + 0.5) * a);
        addParticle(s, 0, 0.4 * a, 1.0, x, Vec3(G * x.z(), 0, 0));
      }
  const Vec3 L(nx * a, nx * a, nz * a);
  const CgGrid grid({CgAxis{2, 0, L.z(), 200}}, Vec3::Zero(), L, {true, true, false}, Vec3::Zero(), L);
  const auto r = coarseGrain(s, groupOf({1}), grid, kernel, {"velocity_gradient", "shear_rate"});
  const auto grad = r.field("velocity_gradient"), rate = r.field("shear_rate");
  ShearResult out;
  for (long k = 0; k < grid.points(); ++k) {
    const double z = grid.axes()[0].coordinate(k);
    if (z < kernel.cutoff() || z > L.z() - kernel.cutoff()) continue;
    ++out.points;
    const auto at = [&](int c) { return grad[static_cast<std::size_t>(9 * k + c)]; };
    out.meanL += at(2) / G;
    out.worstL = std::max(out.worstL, std::abs(at(2) - G) / G);  // xz
    out.worstRate = std::max(out.worstRate, std::abs(rate[static_cast<std::size_t>(k)] - G) / G);
    for (int c = 0; c < 9; ++c)
      if (c != 2) out.worstOther = std::max(out.worstOther, std::abs(at(c)) / G);
  }
  out.meanL /= out.points;
  return out;
}

void expectSimpleShear(const ShearResult& r, double pointwise, double mean) {
  EXPECT_EQ(r.points, 140);  // z from c to 20 a - c
  EXPECT_LE(r.worstL, pointwise);
  EXPECT_LE(r.worstRate, pointwise);
  EXPECT_NEAR(r.meanL, 1.0, mean);  // L_xz / G averaged over whole lattice periods
  EXPECT_LE(r.worstOther, 1e-12);   // v_y = v_z = 0 and nothing resolved in x, y: exactly 0
  recordError("L_xz_max_rel_error", r.worstL);
  recordError("shear_rate_max_rel_error", r.worstRate);
  recordError("L_xz_mean_rel_error", std::abs(r.meanL - 1));
}

}  // namespace

// Lucy with its support c = 3 lattice spacings (standard deviation 0.31 c, about the spacing). The coarse-grained
// V_x is G times the kernel-weighted mean height of the layers, which ripples with the lattice period: L_xz / G
// between 0.986 and 1.013 here (the same lattice sums evaluated independently in numpy): tolerance 2% at each
// point, "a few %" for the discreteness. The ripple averages out over a period (mean 1 + 1.3e-6): 1e-4.
TEST(CgVelocityGradient, SimpleShearWithLucy) {
  expectSimpleShear(simpleShear(kernelOf(CgKernelType::Lucy, 3.0, 1)), 0.02, 1e-4);
}

// The Gaussian with w = the lattice spacing, cut at 3w. Its lattice ripple is smaller than Lucy's (a Gaussian
// kept continuous at its cut-off gives L_xz / G in [0.991, 1.006], mean 1 + 7e-5): tolerance 2% at each point and
// 1e-3 on the mean over whole periods. A kernel's gradient that is the true derivative of the kernel gives
// int x dphi/dx dx = -1 and hence the exact gradient of a linear field in the continuum limit. A Gaussian that
// jumped to 0 at its cut-off (as the first version did) biased every gradient by 1 - phi(c) V_D(c), V_D the
// ball's volume: 0.9733 in 1D, caught by this test (mean 0.97335).
TEST(CgVelocityGradient, SimpleShearWithGaussian) {
  expectSimpleShear(simpleShear(kernelOf(CgKernelType::Gaussian, 1.0, 1)), 0.02, 1e-3);
}
