// Coarse-graining in cylindrical coordinates (library/cg/cg_cylinder.*, cg_cylindrical_sums.cpp) against
// definitions and identities, through CgAccumulator as a stage runs it: the support search against a direct sum
// over every particle; the mass on r-z, r-theta-z and r grids (midpoint rules, with their order); the annulus'
// averages M / V; a rigid rotation and a Couette flow on fine lattices (velocity, shear rate); the per-species
// fields adding up; an axis along [1, 1, 0] giving the fields of the same scene about z; the contact stress'
// integral against the virial; a periodic axis.
// Every reference value is computed here from its definition (the kernel's value, sums over particles); each
// tolerance says where it comes from. The measured errors are recorded as test properties
// (--gtest_output=xml:FILE shows them).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "cg/cg_accumulator.hpp"
#include "cg/cg_cylinder.hpp"
#include "cg/cg_fields.hpp"
#include "cg/cg_kernel.hpp"
#include "cg/cg_settings.hpp"
#include "cg/cg_snapshot.hpp"
#include "cg_synthetic_snapshots.hpp"
#include "io/binary_stream.hpp"

using namespace dpm;
using dpm::test::addPairContact;
using dpm::test::addParticle;
using dpm::test::addWallContact;
using dpm::test::normalVector;

namespace {

constexpr double kPi = std::numbers::pi;

void recordError(const std::string& key, double error) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3e", error);
  testing::Test::RecordProperty(key, text);
}

// A point at (r, theta, z) about the z axis through the origin.
Vec3 at(double r, double theta, double z) { return Vec3(r * std::cos(theta), r * std::sin(theta), z); }

// --- A cylindrical stage, by hand, as readCgSettings makes it ------------------------------------------------

const std::map<std::string, std::vector<int>> kResolved = {{"none", {0, 1, 2}}, {"z", {0, 1}},   {"theta", {0, 2}},
                                                           {"theta_z", {0}},     {"r_theta", {2}}, {"r_theta_z", {}}};

// lo, hi: the [r, theta, z] ranges. The axis: z through the origin, theta from x.
CgSettings cylindrical(const std::string& average, std::vector<long> points, const Vec3& lo, const Vec3& hi,
                       CgKernelType kernel, double width, std::vector<std::string> fields, int species = 1) {
  CgSettings s;
  s.coordinates = CgCoordinates::Cylindrical;
  s.resolved = kResolved.at(average);
  s.points = std::move(points);
  s.bounds = Box{lo, hi};
  s.kernel = kernel;
  s.width = width;
  s.cutoffInWidths = 3;
  s.hasSpecies.assign(static_cast<std::size_t>(species), 1);
  for (int k = 0; k < species; ++k) s.speciesNames.push_back("s" + std::to_string(k));
  s.fields = std::move(fields);
  s.mode = CgTimeMode::Instantaneous;
  s.start = 0, s.end = 1;
  s.domain = Box{Vec3::Constant(-1e3), Vec3::Constant(1e3)};
  return s;
}

struct Result {
  CgSettings settings;
  CgGrid grid;
  CgFrame frame;
  // A field's values (points x components); `group`: "" or a species' name.
  const std::vector<double>& field(const std::string& name, const std::string& group = "") const {
    for (const auto& f : frame.fields)
      if (f.info->name == name && f.group == group) return f.values;
    ADD_FAILURE() << "no field " << name << " " << group;
    static const std::vector<double> none;
    return none;
  }
  // The point's (r, theta, z).
  Vec3 point(long k) const { return cgCylindricalPoint(settings, grid, k); }
};

Result coarseGrain(const CgSettings& settings, const CgSnapshot& snap) {
  CgAccumulator acc(settings);
  auto frames = acc.add(snap);
  EXPECT_EQ(frames.size(), 1u);
  return {settings, acc.grid(), frames.at(0)};
}

double spacing(const CgSettings& s, int axis) {
  for (std::size_t k = 0; k < s.resolved.size(); ++k)
    if (s.resolved[k] == axis) return (s.bounds.max[axis] - s.bounds.min[axis]) / static_cast<double>(s.points[k]);
  return s.bounds.max[axis] - s.bounds.min[axis];
}

double maxAbs(const std::vector<double>& v) {
  double m = 0;
  for (double x : v) m = std::max(m, std::abs(x));
  return m;
}

// --- References by direct summation -----------------------------------------------------------------------------

// The theta samples of ring r of a theta-averaged stage (docs/coarse-graining.md): every reach / 8 of arc, at
// least 16, at theta_min + (t + 1/2) span / n.
long ringSamples(const CgSettings& s, double r, double reach) {
  const double span = s.bounds.max[1] - s.bounds.min[1];
  return std::max(16L, static_cast<long>(std::ceil(span * r * 8 / reach)));
}

// The density, momentum and contact stress at (r, theta, z) from their definitions: the Cartesian kernel summed
// over every particle (and its images one period away along z) and the kernel's line integral along every branch
// (centre to centre, or to the contact point for a wall or a particle outside the z range), vectors and tensors in
// the basis e_r, e_theta, e_z at theta; in 3 dimensions, or in the plane (z averaged: particles within the z range,
// divided by its length).
struct Direct {
  double rho = 0;
  Vec3 j = Vec3::Zero();
  Eigen::Matrix3d sigma = Eigen::Matrix3d::Zero();
};

Direct direct(const CgSnapshot& snap, const CgKernel& k, double r, double theta, double z, bool inPlane, double zLo,
              double zHi, double period) {
  const Vec3 x = at(r, theta, z);
  Eigen::Matrix3d B;  // rows e_r, e_theta, e_z
  B << std::cos(theta), std::sin(theta), 0, -std::sin(theta), std::cos(theta), 0, 0, 0, 1;
  const double scale = inPlane ? 1 / (zHi - zLo) : 1.0;
  auto in = [&](long i) { return i >= 0 && (!inPlane || (snap.position[static_cast<std::size_t>(i)].z() >= zLo &&
                                                          snap.position[static_cast<std::size_t>(i)].z() <= zHi)); };
  auto flat = [&](Vec3 d) {
    if (inPlane) d.z() = 0;
    return d;
  };
  Direct out;
  for (int m = period > 0 ? -1 : 0; m <= (period > 0 ? 1 : 0); ++m) {
    const Vec3 image(0, 0, m * period);
    for (std::size_t i = 0; i < snap.size(); ++i) {
      if (!in(static_cast<long>(i))) continue;
      const double phi = snap.mass[i] * k.value(flat(x - snap.position[i] - image).squaredNorm()) * scale;
      out.rho += phi;
      out.j += phi * (B * snap.velocity[i]);
    }
    for (const CgContact& c : snap.contacts) {
      const bool in1 = in(c.first), in2 = in(c.second);
      if (!in1 && !in2) continue;
      const Vec3 start = in1 ? c.firstCentre : c.secondCentre, end = in1 && in2 ? c.secondCentre : c.point;
      const Vec3 force = in1 ? c.force : Vec3(-c.force);
      const Vec3 p = flat(start + image - x), b = flat(end - start);
      out.sigma += (B * (start - end)) * (B * force).transpose() * k.lineIntegral(p.data(), b.data()) * scale;
    }
  }
  return out;
}

// Particles spread over r < rMax and z in [zLo, zHi] (uniform in area), and some within a kernel's reach of the
// axis: on it, 1e-9 from it, and at 0.05, 0.3, 0.7 reach.
CgSnapshot gasAroundTheAxis(std::mt19937& rng, int n, double rMax, double zLo, double zHi, double reach) {
  std::uniform_real_distribution<double> u(0, 1);
  CgSnapshot s;
  for (int i = 0; i < n; ++i)
    addParticle(s, 0, 0.05, 1 + 0.01 * i, at(rMax * std::sqrt(u(rng)), 2 * kPi * u(rng), zLo + (zHi - zLo) * u(rng)),
                normalVector(rng, 1));
  for (double r : {0.0, 1e-9, 0.05, 0.3, 0.7})
    addParticle(s, 0, 0.05, 2.0, at(r * reach, 2 * kPi * u(rng), zLo + (zHi - zLo) * u(rng)), normalVector(rng, 1));
  return s;
}

double totalMass(const CgSnapshot& s) {
  double m = 0;
  for (double x : s.mass) m += x;
  return m;
}

}  // namespace

// ============================================================================================== support search

// Each theta-resolved point's density, momentum and contact stress are their definitions (Direct, above): the
// support search (z within reach, r within the reach left in the plane, theta within the angle it subtends, every
// theta near the axis, wrapping across theta = 0 on a full turn and from a particle's images a turn away on a
// sector; around each branch's middle, the reach plus its half length) loses no particle and no branch and counts
// none twice, and the vectors and tensors are turned into each point's basis. For r-theta-z, r-theta (the kernel
// in the plane over the z range), a sector across theta = 0 and a periodic axis. Each theta-averaged ring is the
// mean over its samples of the same, each in its own basis (r-z, on a full turn and on a sector). Sums of the
// same terms in another order: tolerance 1e-12 of each field's largest value.
TEST(CgCylindricalSearch, FindsEveryParticleWithinReach) {
  std::mt19937 rng(5);
  const double c = 1.0;  // Lucy's support
  CgSnapshot snap = gasAroundTheAxis(rng, 80, 3.0, 0.5, 3.5, c);
  for (long i = 0; i < 40; ++i) {  // pairs (some across theta = 0, some near the axis) and walls
    const long j = (i * 13 + 5) % static_cast<long>(snap.size());
    const Vec3 ri = snap.position[static_cast<std::size_t>(i)], rj = snap.position[static_cast<std::size_t>(j)];
    addPairContact(snap, i, j, ri + 0.4 * (rj - ri), normalVector(rng, 1));
  }
  for (long i : {2L, 81L, 83L}) {
    const Vec3 r = snap.position[static_cast<std::size_t>(i)];
    addWallContact(snap, i, Vec3(r.x(), r.y(), 0.2), normalVector(rng, 1));
  }
  struct Case {
    const char* label;
    std::string average;
    std::vector<long> points;
    Vec3 lo, hi;
    bool periodic;
  };
  const Case cases[] = {
      {"r-theta-z", "none", {14, 40, 12}, Vec3(0, 0, 0), Vec3(3.5, 2 * kPi, 4), false},
      {"r-theta", "z", {14, 40}, Vec3(0, 0, 1.0), Vec3(3.5, 2 * kPi, 3.0), false},
      {"sector across theta = 0", "none", {10, 9, 6}, Vec3(0.5, -0.7, 0.5), Vec3(3.0, 1.1, 3.5), false},
      {"turn from 300 degrees", "none", {10, 36, 6}, Vec3(0, 5 * kPi / 3, 0.5), Vec3(3.0, 11 * kPi / 3, 3.5), false},
      {"sector from 300 to 640 degrees", "none", {10, 34, 6}, Vec3(0.5, 5 * kPi / 3, 0.5), Vec3(3.0, 32 * kPi / 9, 3.5), false},
      {"periodic axis", "none", {8, 24, 16}, Vec3(0, 0, 0), Vec3(3.5, 2 * kPi, 4), true},
      {"r-z", "theta", {14, 12}, Vec3(0, 0, 0), Vec3(3.5, 2 * kPi, 4), false},
      {"r-z sector", "theta", {10, 6}, Vec3(0.5, -0.7, 0.5), Vec3(3.0, 1.1, 3.5), false},
  };
  for (const Case& cs : cases) {
    CgSettings s = cylindrical(cs.average, cs.points, cs.lo, cs.hi, CgKernelType::Lucy, c,
                               {"density", "momentum", "contact_stress"});
    const double period = cs.periodic ? 4.0 : 0.0;
    CgSnapshot scene = snap;
    if (cs.periodic) {  // the domain periodic along z over [0, 4): some particles a little beyond a face
      s.axialPeriodic = true, s.axialPeriod = period, s.axialPeriodStart = 0;
      for (std::size_t i = 0; i < 6; ++i) scene.position[i].z() = i % 2 ? 4.1 - 0.05 * i : -0.1 + 0.05 * i;
      for (CgContact& ct : scene.contacts) {  // the branches as the contacts see them
        const Vec3 shift = scene.position[static_cast<std::size_t>(ct.first)] - ct.firstCentre;
        ct.firstCentre += shift, ct.secondCentre += shift, ct.point += shift;
      }
    }
    const Result r = coarseGrain(s, scene);
    const bool inPlane = cs.average == "z";
    const CgKernel k(CgKernelType::Lucy, c, c, inPlane ? 2 : 3);
    const auto &rho = r.field("density"), &j = r.field("momentum"), &sigma = r.field("contact_stress");
    double worst[3] = {0, 0, 0};
    for (long p = 0; p < r.grid.points(); ++p) {
      const Vec3 q = r.point(p);
      Direct want;
      if (cs.average == "theta") {  // the mean over the ring's samples
        const long n = ringSamples(s, q[0], c);
        const double span = s.bounds.max[1] - s.bounds.min[1];
        for (long t = 0; t < n; ++t) {
          const Direct d = direct(scene, k, q[0], s.bounds.min[1] + (t + 0.5) * span / n, q[2], false, 0, 0, period);
          want.rho += d.rho / n, want.j += d.j / n, want.sigma += d.sigma / n;
        }
      } else {
        want = direct(scene, k, q[0], q[1], q[2], inPlane, s.bounds.min[2], s.bounds.max[2], period);
      }
      const auto u = static_cast<std::size_t>(p);
      worst[0] = std::max(worst[0], std::abs(rho[u] - want.rho));
      for (int a = 0; a < 3; ++a) worst[1] = std::max(worst[1], std::abs(j[3 * u + a] - want.j[a]));
      for (int a = 0; a < 9; ++a) worst[2] = std::max(worst[2], std::abs(sigma[9 * u + a] - want.sigma(a / 3, a % 3)));
    }
    const char* names[3] = {"density", "momentum", "contact_stress"};
    for (int f = 0; f < 3; ++f) {
      const double scale = maxAbs(r.field(names[f]));
      ASSERT_GT(scale, 0.0) << cs.label << " " << names[f];
      EXPECT_LE(worst[f], 1e-12 * scale) << cs.label << " " << names[f];
      recordError(std::string(cs.label) + "_" + names[f] + "_error_over_max", worst[f] / scale);
    }
  }
}

// ======================================================================================================= mass

namespace {

// The midpoint rule over r from the axis: sum_k g(r_k) h = int_0^R g dr + (h^2 / 24) g'(0) + O(h^4) for a g that
// vanishes with its derivatives at R (beyond every kernel's reach), by Euler-Maclaurin. The mass' integrand
// g(r) = r int rho dtheta dz is odd in r about the axis (rho is smooth there), so g'(0) = int rho(0) dtheta dz is not
// 0 when particles are within reach of the axis: the sum is O(h^2) off M. Subtracting (h^2 / 24) times
// sum_theta,z rho(r_0) dtheta dz (rho at the first ring, h / 2 from the axis: O(h^2) off rho(0)) leaves O(h^4).
struct MassSums {
  double raw = 0, axisTerm = 0;
};

MassSums massOnGrid(const Result& r) {
  const auto& rho = r.field("density");
  const CgSettings& s = r.settings;
  const double hr = spacing(s, 0), cellOfRing = spacing(s, 1) * spacing(s, 2);  // dtheta dz (or the ranges)
  MassSums m;
  for (long k = 0; k < r.grid.points(); ++k) {
    const Vec3 q = r.point(k);
    const double value = rho[static_cast<std::size_t>(k)] * cellOfRing;
    m.raw += value * q[0] * hr;
    if (r.grid.indices(k)[0] == 0) m.axisTerm += hr * hr / 24 * value;
  }
  return m;
}

}  // namespace

// On an r-z grid (theta averaged) and an r-theta-z grid, from 0 to beyond every kernel's reach in r and z, with 5
// of 85 particles within reach of the axis (one on it): sum rho r dr dtheta dz = M up to the midpoint rules'
// errors. theta: the ring samples (r-z) or grid points (r-theta-z) every c/8 of arc (at r = 4, as far as the
// particles reach), a periodic trapezoid rule on a C2 function (Lucy), O((h/c)^4) with a small constant; z:
// interior, O(h^4); r: the axis term above, O(h^2), then O(h^4). With h = c/16 in r and z: (h/c)^4 = 1.5e-5 times
// Euler-Maclaurin's constants (7/5760 times Lucy's third derivative's jump, 24 phi(0)/c^3 per end: ~2e-6;
// measured 5.8e-7): tolerance 2e-6 relative after the axis term, and the axis term itself must be what is off (raw
// error 1.3e-4, within 10% of it and above 1e-4).
TEST(CgCylindricalMass, IntegratesToTheMassOnRzAndRThetaZGrids) {
  std::mt19937 rng(11);
  const double c = 1.0;
  const CgSnapshot snap = gasAroundTheAxis(rng, 80, 3.0, 1.5, 3.5, c);
  const double M = totalMass(snap);
  struct Case {
    const char* label;
    std::string average;
    std::vector<long> points;
  };
  const Case cases[] = {{"r-z", "theta", {72, 80}}, {"r-theta-z", "none", {72, 200, 80}}};
  for (const Case& cs : cases) {
    const CgSettings s =
        cylindrical(cs.average, cs.points, Vec3(0, 0, 0), Vec3(4.5, 2 * kPi, 5), CgKernelType::Lucy, c, {"density"});
    const MassSums m = massOnGrid(coarseGrain(s, snap));
    const double corrected = m.raw - m.axisTerm;
    EXPECT_NEAR(corrected / M, 1.0, 2e-6) << cs.label;
    EXPECT_GT(m.axisTerm / M, 1e-4) << cs.label;
    EXPECT_NEAR((m.raw - M) / m.axisTerm, 1.0, 0.1) << cs.label;
    recordError(std::string(cs.label) + "_raw_rel_error", std::abs(m.raw - M) / M);
    recordError(std::string(cs.label) + "_rel_error_after_axis_term", std::abs(corrected - M) / M);
  }
}

// Without particles near the axis g'(0) = 0 and the r grid needs no axis term: r only (theta and z averaged over
// [1, 4], the particles within it), the Gaussian (w = c/3) this time: sum rho 2 pi r L dr = M. The Gaussian cut at
// 3w is continuous with a slope jump at its cut-off (phi'(c) / max phi' ~ 5%): the ring samples every c/8 of arc
// then err by O((c/8)^2) times that jump, not O(h^4): measured 9.3e-6 (1.1e-6 with samples every c/16, the r grid
// at h = c/24 below that); tolerance 3e-5.
TEST(CgCylindricalMass, IntegratesToTheMassOnAnRProfile) {
  std::mt19937 rng(12);
  const double w = 1.0 / 3, c = 3 * w;
  CgSnapshot snap;
  std::uniform_real_distribution<double> u(0, 1);
  double inside = 0;
  for (int i = 0; i < 60; ++i) {
    const double z = 0.5 + 4 * u(rng), m = 1 + 0.02 * i;
    addParticle(snap, 0, 0.05, m, at(1.2 + 2 * std::sqrt(u(rng)), 2 * kPi * u(rng), z));
    if (z >= 1 && z <= 4) inside += m;
  }
  const CgSettings s =
      cylindrical("theta_z", {108}, Vec3(0, 0, 1), Vec3(4.5, 2 * kPi, 4), CgKernelType::Gaussian, w, {"density"});
  const MassSums m = massOnGrid(coarseGrain(s, snap));
  EXPECT_NEAR(m.raw / inside, 1.0, 3e-5);
  EXPECT_LT(m.axisTerm / inside, 1e-300);  // nothing reaches the axis
  recordError("rel_error", std::abs(m.raw - inside) / inside);
}

// Averaged over the annular sector r in [1, 3], theta in [30, 200] degrees (and z in [1, 4]), the kernel is
// 1 / V with V = (theta span / 2) (3^2 - 1^2) x 3: the density is the mass of the particles inside over V, every
// particle outside (in r, in theta, in z, across theta = 0) left out. Resolved in z only (r_theta), the z
// profile's sum rho A dz over a grid beyond the kernel's reach is that mass (Lucy, h = c/16, interior: O(h^4),
// measured ~1e-7, tolerance 1e-6). The velocity: each particle's own basis, so a rigid rotation v = W x x gives
// V_theta = W sum m r / sum m and V_r = V_z = 0 exactly. Tolerance 1e-12 relative (sums of ~40 terms, and
// rotations into each particle's basis).
TEST(CgCylindricalMass, AnnulusAveragesAreTheMassOverTheVolume) {
  std::mt19937 rng(13);
  std::uniform_real_distribution<double> u(0, 1);
  const double lo = 30 * kPi / 180, hi = 200 * kPi / 180, W = 0.7;
  CgSnapshot snap;
  double inside = 0, insideZ = 0, weightedR = 0;
  for (int i = 0; i < 120; ++i) {
    const double r = 0.5 + 3 * u(rng), theta = 2 * kPi * u(rng), z = 0.5 + 4 * u(rng), m = 1 + 0.01 * i;
    addParticle(snap, 0, 0.05, m, at(r, theta, z), W * Vec3(-r * std::sin(theta), r * std::cos(theta), 0));
    const bool inSector = r >= 1 && r <= 3 && theta >= lo && theta <= hi;
    if (inSector) insideZ += m;
    if (inSector && z >= 1 && z <= 4) inside += m, weightedR += m * r;
  }
  const double V = 0.5 * (hi - lo) * (9 - 1) * 3;
  const Result all = coarseGrain(cylindrical("r_theta_z", {}, Vec3(1, lo, 1), Vec3(3, hi, 4), CgKernelType::Lucy, 1,
                                             {"density", "velocity"}),
                                 snap);
  ASSERT_EQ(all.field("density").size(), 1u);
  EXPECT_NEAR(all.field("density")[0], inside / V, 1e-12 * inside / V);
  const auto& vel = all.field("velocity");
  EXPECT_NEAR(vel[1], W * weightedR / inside, 1e-12 * W * 3);
  EXPECT_NEAR(vel[0], 0.0, 1e-12 * W * 3);  // the rotation into each particle's basis: round-off
  EXPECT_EQ(vel[2], 0.0);
  recordError("annulus_density_rel_error", std::abs(all.field("density")[0] - inside / V) / (inside / V));

  const CgSettings profile =
      cylindrical("r_theta", {96}, Vec3(1, lo, -0.5), Vec3(3, hi, 5.5), CgKernelType::Lucy, 1, {"density"});
  const Result z = coarseGrain(profile, snap);
  double sum = 0;
  for (double rho : z.field("density")) sum += rho * spacing(profile, 2) * 0.5 * (hi - lo) * 8;
  EXPECT_NEAR(sum / insideZ, 1.0, 1e-6);
  recordError("z_profile_rel_error", std::abs(sum - insideZ) / insideZ);
}

// ================================================================================================== rotation

namespace {

// A simple cubic lattice (spacing a, unit masses) filling the cylinder r <= R, z in [0, H], each particle moving
// with v(x): a continuum to the kernel where its support lies inside (a = c/6).
template <class Velocity>
CgSnapshot latticeCylinder(double a, double R, double H, double rInner, Velocity v) {
  CgSnapshot s;
  const int n = static_cast<int>(std::ceil(R / a));
  for (int i = -n; i <= n; ++i)
    for (int j = -n; j <= n; ++j)
      for (int k = 0; (k + 0.5) * a <= H; ++k) {
        const Vec3 x((i + 0.5) * a, (j + 0.5) * a, (k + 0.5) * a);
        const double r = std::hypot(x.x(), x.y());
        if (r > R || r < rInner) continue;
        addParticle(s, 0, 0.1 * a, 1.0, x, v(x));
      }
  return s;
}

struct FlowErrors {
  double velocityR = 0, velocityTheta = 0, velocityZ = 0, shear = 0;
  int points = 0;
};

// The largest errors over the grid of V_r, V_theta - want(r), V_z (over `scale`) and of the shear rate against
// rate(r) (over `rateScale`).
template <class Want, class Rate>
FlowErrors flowErrors(const Result& r, Want want, Rate rate, double scale, double rateScale) {
  const auto& V = r.field("velocity");
  const auto& shear = r.field("shear_rate");
  FlowErrors e;
  for (long k = 0; k < r.grid.points(); ++k) {
    const double radius = r.point(k)[0];
    const double* v = V.data() + 3 * k;
    e.velocityR = std::max(e.velocityR, std::abs(v[0]) / scale);
    e.velocityTheta = std::max(e.velocityTheta, std::abs(v[1] - want(radius)) / scale);
    e.velocityZ = std::max(e.velocityZ, std::abs(v[2]) / scale);
    e.shear = std::max(e.shear, std::abs(shear[static_cast<std::size_t>(k)] - rate(radius)) / rateScale);
    ++e.points;
  }
  return e;
}

}  // namespace

// A rigid rotation v = W x x (W along the axis) of a lattice (a = c/12, Lucy, c = 3): at every point whose kernel
// lies inside the lattice, all within c of the axis here (r from c/24 to c), V_theta = W r, V_r = V_z = 0 and the
// shear rate (from the symmetric part of the velocity gradient: L is antisymmetric) 0, on an r-z grid (the ring
// samples' mean, each in its own basis: the mean of the gradient's rotated components gives the cylindrical
// connection terms) and on an r-theta-z grid. Cartesian coarse-graining of a linear field over a uniform density is
// exact in the continuum (the kernel is even); on the lattice V = W x (the kernel-weighted mean position), which
// differs from x by the lattice sums' error. Lucy is C2 (its third derivative jumps at c): its Fourier transform
// falls as (kc)^-5, its gradient's as (kc)^-4, and the lattice sums err by about that at k = 2 pi / a: measured
// 8.6e-7 W c for V and 9.8e-5 W for the shear rate at a = c/12 (2e-5 and 1.2e-3 at a = c/6, 24 and 12 times more,
// as (kc)^-5 and (kc)^-4 say): tolerance 1e-5 W c and 5e-4 W. V_z is 0 exactly (every v_z is).
TEST(CgCylindricalFlow, RigidRotationHasNoShear) {
  const double c = 3.0, a = c / 12, W = 0.8, R = 2 * c + 0.5, H = 2 * c + 1;
  const CgSnapshot snap = latticeCylinder(a, R, H, 0, [&](const Vec3& x) -> Vec3 { return W * Vec3(-x.y(), x.x(), 0); });
  const std::vector<std::string> fields = {"velocity", "shear_rate"};
  const Result rz = coarseGrain(cylindrical("theta", {12, 2}, Vec3(0, 0, 3.25), Vec3(3, 2 * kPi, 3.75), CgKernelType::Lucy,
                                            c, fields), snap);
  const Result rtz = coarseGrain(cylindrical("none", {12, 24, 2}, Vec3(0, 0, 3.25), Vec3(3, 2 * kPi, 3.75),
                                             CgKernelType::Lucy, c, fields), snap);
  for (const Result* r : {&rz, &rtz}) {
    const std::string label = r == &rz ? "r-z" : "r-theta-z";
    const FlowErrors e = flowErrors(*r, [&](double radius) { return W * radius; }, [](double) { return 0.0; }, W * c, W);
    EXPECT_LE(e.velocityR, 1e-5) << label;
    EXPECT_LE(e.velocityTheta, 1e-5) << label;
    EXPECT_EQ(e.velocityZ, 0.0) << label;
    EXPECT_LE(e.shear, 5e-4) << label;
    recordError(label + "_v_r_over_Wc", e.velocityR);
    recordError(label + "_v_theta_error_over_Wc", e.velocityTheta);
    recordError(label + "_shear_rate_over_W", e.shear);
  }
}

// A Couette flow v_theta = A r + B / r in the annulus 1.5 c < r < 4.5 c (the lattice has no particle nearer the
// axis): the shear rate is |r d(v_theta / r)/dr| = 2 |B| / r^2, from the cylindrical velocity gradient (dv_theta/dr
// and the connection term -v_theta / r). Each Cartesian component of B e_theta / r is harmonic, and the mean of a
// harmonic function over a sphere is its value at the centre: an even kernel smooths v exactly (W x x is linear),
// so in the continuum the coarse-grained V and its gradient are exact where the kernel lies inside the annulus
// (r from 2.5 c to 3.5 c here). The lattice (a = c/8, Lucy) errs as in RigidRotationHasNoShear: measured 1.4e-6
// for V_theta (relative to B / 2.5 c) and 3.0e-4 for the shear rate (relative to 2 B / (3.5 c)^2); tolerance 1e-5
// and 2e-3.
TEST(CgCylindricalFlow, CouetteShearRateIsTwoBOverRSquared) {
  const double c = 2.0, a = c / 8, A = 0.3, B = 40.0, H = 2 * c + 0.5;
  auto v = [&](const Vec3& x) {
    const double r2 = x.x() * x.x() + x.y() * x.y(), s = A + B / r2;  // v_theta / r
    return Vec3(-s * x.y(), s * x.x(), 0);
  };
  const CgSnapshot snap = latticeCylinder(a, 4.5 * c, H, 1.5 * c, v);
  const std::vector<std::string> fields = {"velocity", "shear_rate"};
  const Vec3 lo(2.5 * c, 0, 2), hi(3.5 * c, 2 * kPi, 2.5);
  const Result rz = coarseGrain(cylindrical("theta", {6, 2}, lo, hi, CgKernelType::Lucy, c, fields), snap);
  const Result rtz = coarseGrain(cylindrical("none", {6, 48, 2}, lo, hi, CgKernelType::Lucy, c, fields), snap);
  for (const Result* r : {&rz, &rtz}) {
    const std::string label = r == &rz ? "r-z" : "r-theta-z";
    const double rate = 2 * B / (12.25 * c * c);  // at the largest r: the smallest rate, the scale of the errors
    const FlowErrors e = flowErrors(*r, [&](double radius) { return A * radius + B / radius; },
                                    [&](double radius) { return 2 * B / (radius * radius); }, B / (2.5 * c), rate);
    EXPECT_EQ(e.points, r == &rz ? 12 : 576) << label;
    EXPECT_LE(e.velocityR, 1e-5) << label;
    EXPECT_LE(e.velocityTheta, 1e-5) << label;
    EXPECT_LE(e.shear, 2e-3) << label;
    recordError(label + "_v_theta_rel_error", e.velocityTheta);
    recordError(label + "_shear_rate_rel_error", e.shear);
  }
}

// ================================================================================================ contacts

namespace {

// Two species around the axis, contacts within and between them (the contact point between the centres), walls
// below some: the scene of the per-species, rotated-axis and virial tests.
CgSnapshot twoSpeciesScene(std::mt19937& rng, double rMin) {
  std::uniform_real_distribution<double> u(0, 1);
  CgSnapshot s;
  for (int i = 0; i < 40; ++i)
    addParticle(s, i % 2, 0.1, 1 + 0.05 * i, at(rMin + (2.5 - rMin) * u(rng), 2 * kPi * u(rng), 2 + 2 * u(rng)),
                normalVector(rng, 1));
  std::uniform_real_distribution<double> along(0.3, 0.7);
  for (int k = 0; k < 40; ++k) {
    const long i = k, j = (k * 7 + 3) % 40;
    if (i == j) continue;
    const Vec3 ri = s.position[static_cast<std::size_t>(i)];
    Vec3 rj = s.position[static_cast<std::size_t>(j)];
    rj = ri + 0.6 * (rj - ri).normalized();  // a short branch: the contact's second centre as the contact sees it
    addPairContact(s, i, j, ri + along(rng) * (rj - ri), normalVector(rng, 1));
    s.contacts.back().secondCentre = rj;
  }
  for (long i : {3L, 8L, 21L}) {
    const Vec3 r = s.position[static_cast<std::size_t>(i)];
    addWallContact(s, i, Vec3(r.x(), r.y(), 1.5), normalVector(rng, 1));
  }
  return s;
}

}  // namespace

// The per-species fields add up to the whole's at every point: density, momentum, contact stress (a contact
// between the species is split at its contact point, and the two halves' line integrals add up to the whole
// branch's) and interaction force (the species' forces on each other cancel, the walls' remain), on r-theta-z,
// r-z and z (over the annulus) grids. Round-off: tolerance 1e-10 of the largest value.
TEST(CgCylindricalSpecies, PerSpeciesFieldsSumToTheTotal) {
  std::mt19937 rng(21);
  const CgSnapshot s = twoSpeciesScene(rng, 0.0);
  const std::vector<std::string> names = {"density", "momentum", "contact_stress", "interaction_force"};
  struct Case {
    const char* label;
    std::string average;
    std::vector<long> points;
  };
  const Case cases[] = {{"r-theta-z", "none", {12, 24, 10}}, {"r-z", "theta", {12, 10}}, {"z", "r_theta", {20}}};
  for (const Case& cs : cases) {
    CgSettings settings =
        cylindrical(cs.average, cs.points, Vec3(0, 0, 1), Vec3(3.5, 2 * kPi, 5), CgKernelType::Lucy, 0.8, names, 2);
    settings.perSpecies = true;
    const Result r = coarseGrain(settings, s);
    for (const auto& name : names) {
      const auto& total = r.field(name);
      const auto &a = r.field(name, "s0"), &b = r.field(name, "s1");
      const double scale = std::max(maxAbs(total), maxAbs(a));
      ASSERT_GT(scale, 0.0) << cs.label << " " << name;
      double worst = 0;
      for (std::size_t k = 0; k < total.size(); ++k) worst = std::max(worst, std::abs(a[k] + b[k] - total[k]));
      EXPECT_LE(worst, 1e-10 * scale) << cs.label << " " << name;
      recordError(std::string(cs.label) + "_" + name + "_error_over_max", worst / scale);
    }
  }
}

// The scene rotated so that the axis is [1, 1, 0] / sqrt 2 through (0.3, -0.2, 0.5), theta_zero z (the default
// for that axis), and every position, velocity, force and normal rotated with it, gives the fields of the scene
// about z, component for component (they are in the local basis): density, velocity, stress, velocity gradient,
// fabric and interaction force on r-theta-z, r-z and z (annulus) grids. Round-off in the rotations: tolerance
// 1e-10 of each field's largest value.
TEST(CgCylindricalAxis, AnAxisAcrossTheBoxGivesTheFieldsOfTheSameSceneAboutZ) {
  std::mt19937 rng(22);
  const CgSnapshot s = twoSpeciesScene(rng, 0.0);
  const Vec3 n = Vec3(1, 1, 0).normalized(), e1(0, 0, 1), e2 = n.cross(e1), shift(0.3, -0.2, 0.5);
  Eigen::Matrix3d rot;
  rot.col(0) = e1, rot.col(1) = e2, rot.col(2) = n;  // x -> e1, y -> e2, z -> n
  ASSERT_NEAR(rot.determinant(), 1.0, 1e-14);
  CgSnapshot t = s;
  for (std::size_t i = 0; i < t.size(); ++i) t.position[i] = shift + rot * s.position[i], t.velocity[i] = rot * s.velocity[i];
  for (CgContact& c : t.contacts) {
    c.point = shift + rot * c.point, c.firstCentre = shift + rot * c.firstCentre;
    c.secondCentre = shift + rot * c.secondCentre;
    c.force = rot * c.force, c.normal = rot * c.normal;
  }
  const std::vector<std::string> names = {"density", "velocity", "stress", "velocity_gradient", "fabric",
                                          "interaction_force"};
  struct Case {
    const char* label;
    std::string average;
    std::vector<long> points;
  };
  const Case cases[] = {{"r-theta-z", "none", {10, 16, 8}}, {"r-z", "theta", {10, 8}}, {"z", "r_theta", {16}}};
  for (const Case& cs : cases) {
    const CgSettings about =
        cylindrical(cs.average, cs.points, Vec3(0, 0, 1), Vec3(3.5, 2 * kPi, 5), CgKernelType::Lucy, 0.8, names, 2);
    CgSettings across = about;
    across.axisPoint = shift, across.axisDirection = n, across.thetaZero = e1;
    const Result a = coarseGrain(about, s), b = coarseGrain(across, t);
    for (const auto& name : names) {
      const auto &fa = a.field(name), &fb = b.field(name);
      const double scale = maxAbs(fa);
      ASSERT_GT(scale, 0.0) << cs.label << " " << name;
      double worst = 0;
      for (std::size_t k = 0; k < fa.size(); ++k) worst = std::max(worst, std::abs(fa[k] - fb[k]));
      EXPECT_LE(worst, 1e-10 * scale) << cs.label << " " << name;
      recordError(std::string(cs.label) + "_" + name + "_diff_over_max", worst / scale);
    }
  }
}

// The contact stress integrates to the virial sum of l (x) f (each branch's line integral of the kernel integrates
// to one over space), for contacts and walls at r >= 1.2 (more than the kernel's reach, 0.8, from the axis: the r
// midpoint rule has no axis term, as in IntegratesToTheMassOnRzAndRThetaZGrids). r-theta-z: each point's tensor
// turned back into Cartesian components (B^T sigma B, B's rows e_r, e_theta, e_z) and summed over r dr dtheta dz
// gives every component of the virial. r-z: the ring mean of the tensors in each sample's basis keeps what a turn
// about the axis keeps: sigma_zz, sigma_rr + sigma_thetatheta (= xx + yy) and sigma_rtheta - sigma_thetar (= xy -
// yx). Midpoint rules on Lucy (C2) with h = c/16 in r and z, theta every c/8 of arc or closer: O(h^4), measured
// 9e-9 (r-theta-z) and 2e-8 (r-z) relative to sum |l| |f|; tolerance 1e-6.
TEST(CgCylindricalStress, ContactStressIntegratesToTheVirial) {
  std::mt19937 rng(23);
  const CgSnapshot s = twoSpeciesScene(rng, 1.2);
  Eigen::Matrix3d virial = Eigen::Matrix3d::Zero();
  double scale = 0;
  for (const CgContact& c : s.contacts) {
    const Vec3 l = c.firstCentre - (c.second >= 0 ? c.secondCentre : c.point);
    virial += l * c.force.transpose();
    scale += l.norm() * c.force.norm();
  }
  const double c = 0.8, h = c / 16;
  const CgSettings rtz = cylindrical("none", {static_cast<long>(std::lround(4.0 / h)), 160, static_cast<long>(std::lround(4.6 / h))},
                                     Vec3(0, 0, 0.7), Vec3(4.0, 2 * kPi, 5.3), CgKernelType::Lucy, c, {"contact_stress"}, 2);
  const Result a = coarseGrain(rtz, s);
  Eigen::Matrix3d sum = Eigen::Matrix3d::Zero();
  const auto& sigma = a.field("contact_stress");
  const double cell = spacing(rtz, 0) * spacing(rtz, 1) * spacing(rtz, 2);
  for (long k = 0; k < a.grid.points(); ++k) {
    const Vec3 q = a.point(k);
    Eigen::Matrix3d B;
    B << std::cos(q[1]), std::sin(q[1]), 0, -std::sin(q[1]), std::cos(q[1]), 0, 0, 0, 1;
    const Eigen::Matrix3d local = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(sigma.data() + 9 * k);
    sum += B.transpose() * local * B * q[0] * cell;
  }
  const double worst = (sum - virial).cwiseAbs().maxCoeff() / scale;
  EXPECT_LE(worst, 1e-6);
  recordError("r-theta-z_rel_error", worst);

  const CgSettings rz = cylindrical("theta", {static_cast<long>(std::lround(4.0 / h)), static_cast<long>(std::lround(4.6 / h))},
                                    Vec3(0, 0, 0.7), Vec3(4.0, 2 * kPi, 5.3), CgKernelType::Lucy, c, {"contact_stress"}, 2);
  const Result b = coarseGrain(rz, s);
  const auto& mean = b.field("contact_stress");
  double zz = 0, inPlane = 0, antisymmetric = 0;
  const double ring = spacing(rz, 0) * spacing(rz, 2) * 2 * kPi;
  for (long k = 0; k < b.grid.points(); ++k) {
    const double* t = mean.data() + 9 * k;
    const double w = b.point(k)[0] * ring;
    zz += t[8] * w, inPlane += (t[0] + t[4]) * w, antisymmetric += (t[1] - t[3]) * w;
  }
  const double errors[3] = {std::abs(zz - virial(2, 2)), std::abs(inPlane - virial(0, 0) - virial(1, 1)),
                            std::abs(antisymmetric - virial(0, 1) + virial(1, 0))};
  for (double e : errors) EXPECT_LE(e / scale, 1e-6);
  recordError("r-z_rel_error", *std::max_element(errors, errors + 3) / scale);
}

// A checkpoint of a theta-averaged stage (its ring samples follow the kernel's reach, set by the first sample from
// width_in_diameters) restores to the same frame, bit for bit.
TEST(CgCylindricalState, ResumesTheRingSamplesFromTheKernelWidth) {
  std::mt19937 rng(24);
  CgSnapshot s = twoSpeciesScene(rng, 0.0);
  CgSettings settings = cylindrical("theta", {10, 8}, Vec3(0, 0, 1), Vec3(3.5, 2 * kPi, 5), CgKernelType::Lucy, 0,
                                    {"density", "velocity", "stress"}, 2);
  settings.widthInDiameters = 4;
  settings.mode = CgTimeMode::Average;
  CgAccumulator whole(settings), first(settings);
  for (CgAccumulator* acc : {&whole, &first}) EXPECT_TRUE(acc->add(s).empty());
  BinaryWriter out;
  first.saveState(out);
  CgAccumulator second(settings);
  BinaryReader in(out.bytes(), "test state");
  second.restoreState(in);
  for (std::size_t i = 0; i < s.size(); ++i) s.position[i] += Vec3(0.01, -0.02, 0.03);
  EXPECT_TRUE(whole.add(s).empty());
  EXPECT_TRUE(second.add(s).empty());
  const auto a = whole.finish(), b = second.finish();
  ASSERT_EQ(a.size(), 1u);
  ASSERT_EQ(b.size(), 1u);
  ASSERT_EQ(a[0].fields.size(), b[0].fields.size());
  for (std::size_t f = 0; f < a[0].fields.size(); ++f) EXPECT_EQ(a[0].fields[f].values, b[0].fields[f].values);
}
