#include "cg/cg_cylinder.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "cg/cg_fields.hpp"
#include "core/periodic_wrap.hpp"

namespace dpm {
namespace {

constexpr double kTurn = 2 * std::numbers::pi;
// Theta averaged: each ring is sampled every reach / kSamplesPerReach of its arc, and at least kMinSamples times
// (the local basis turns with theta: the mean of cos^2 over the samples is 1/2 exactly from 3 samples on).
constexpr double kSamplesPerReach = 8;
constexpr long kMinSamples = 16;

}  // namespace

CgCylinderFrame::CgCylinderFrame(const CgSettings& s)
    : point(s.axisPoint), e1(s.thetaZero), e2(s.axisDirection.cross(s.thetaZero)), axis(s.axisDirection) {}

Vec3 CgCylinderFrame::toFrame(const Vec3& x) const {
  const Vec3 d = x - point;
  return Vec3(d.dot(e1), d.dot(e2), d.dot(axis));
}

Vec3 CgCylinderFrame::components(const Vec3& v) const { return Vec3(v.dot(e1), v.dot(e2), v.dot(axis)); }

Vec3 CgCylinderFrame::position(double r, double theta, double z) const {
  return point + r * (std::cos(theta) * e1 + std::sin(theta) * e2) + z * axis;
}

CgGrid cgCylindricalGrid(const CgSettings& s) {
  std::vector<CgAxis> axes;
  for (std::size_t k = 0; k < s.resolved.size(); ++k) {
    const int c = s.resolved[k];
    const bool periodic = c == 2 && s.axialPeriodic;
    axes.push_back({c, s.bounds.min[c], s.bounds.max[c], s.points[k], periodic, periodic ? s.axialPeriod : 0.0});
  }
  return CgGrid(std::move(axes), s.bounds.min, s.bounds.max, {false, false, s.axialPeriodic},
                Vec3(0, 0, s.axialPeriodStart), Vec3(0, 0, s.axialPeriod));
}

Vec3 cgCylindricalPoint(const CgSettings& s, const CgGrid& grid, long flat) {
  Vec3 q = 0.5 * (s.bounds.min + s.bounds.max);
  const auto k = grid.indices(flat);
  for (std::size_t a = 0; a < grid.axes().size(); ++a) q[grid.axes()[a].axis] = grid.axes()[a].coordinate(k[a]);
  return q;
}

CgCylinder::CgCylinder(const CgSettings& s) : frame_(s) {
  long n[3] = {1, 1, 1};
  for (std::size_t k = 0; k < s.resolved.size(); ++k) {
    resolves_[s.resolved[k]] = true;
    n[s.resolved[k]] = s.points[k];
  }
  nR_ = n[0], nTheta_ = n[1], nZ_ = n[2];
  rLo_ = s.bounds.min[0], rHi_ = s.bounds.max[0], hR_ = (rHi_ - rLo_) / static_cast<double>(nR_);
  thetaLo_ = s.bounds.min[1], thetaSpan_ = s.bounds.max[1] - s.bounds.min[1];
  zLo_ = s.bounds.min[2], zHi_ = s.bounds.max[2], hZ_ = (zHi_ - zLo_) / static_cast<double>(nZ_);
  periodic_ = s.axialPeriodic, period_ = s.axialPeriod, periodStart_ = s.axialPeriodStart;
  if (resolves_[1] || !resolves_[0]) setReach(0);  // theta resolved or the annulus: nothing depends on the kernel
}

int CgCylinder::kernelDims() const {
  if (!resolves_[0]) return resolves_[2] ? 1 : 0;
  return resolves_[2] ? 3 : 2;
}

void CgCylinder::setReach(double reach) {
  const bool sampled = resolves_[0] && !resolves_[1];
  ringSamples_.assign(static_cast<std::size_t>(nR_), nTheta_);
  if (sampled)
    for (long j = 0; j < nR_; ++j) {
      const double arc = thetaSpan_ * (rLo_ + (static_cast<double>(j) + 0.5) * hR_);
      ringSamples_[static_cast<std::size_t>(j)] =
          std::max(kMinSamples, static_cast<long>(std::ceil(arc * kSamplesPerReach / reach)));
    }
  const long points = (resolves_[0] ? nR_ : 1) * (resolves_[1] ? nTheta_ : 1) * (resolves_[2] ? nZ_ : 1);
  const double length = resolves_[2] ? 1.0 : zHi_ - zLo_;
  const double sector = 0.5 * thetaSpan_ * (rHi_ * rHi_ - rLo_ * rLo_);
  measure_.resize(static_cast<std::size_t>(points));
  for (long k = 0; k < points; ++k) {
    const double across = resolves_[1] ? 1.0 : resolves_[0] ? static_cast<double>(samples(k % nR_)) : sector;
    measure_[static_cast<std::size_t>(k)] = across * length;
  }
}

Vec3 CgCylinder::cylindrical(const Vec3& xf) const {
  return Vec3(std::hypot(xf[0], xf[1]), wrapIntoPeriod(std::atan2(xf[1], xf[0]), thetaLo_, kTurn), xf[2]);
}

bool CgCylinder::inRange(const Vec3& q) const {
  if (!resolves_[2]) {
    const double z = periodic_ ? wrapIntoPeriod(q[2], periodStart_, period_) : q[2];
    if (z < zLo_ || z > zHi_) return false;
  }
  if (!resolves_[0]) return q[0] >= rLo_ && q[0] <= rHi_ && q[1] <= thetaLo_ + thetaSpan_;
  return true;
}

const std::vector<CgRingHit>& CgCylinder::near(const Vec3& xf, double reach) const {
  hits_.clear();
  z_.clear();
  if (resolves_[2]) {
    for (int m = periodic_ ? -1 : 0; m <= (periodic_ ? 1 : 0); ++m) {
      const double zc = xf[2] + m * period_;
      const auto [first, last] = cgCentresWithin(zc - reach, zc + reach, zLo_, hZ_, nZ_);
      for (long k = first; k <= last; ++k) z_.push_back({k, zLo_ + (static_cast<double>(k) + 0.5) * hZ_ - zc});
    }
  } else {
    z_.push_back({0, 0.0});  // z averaged: the kernel in the plane
  }
  const double ri = std::hypot(xf[0], xf[1]), thetaI = cylindrical(xf)[1];  // in [theta_min, theta_min + 2 pi)
  for (const ZEntry& e : z_) {
    const double rho2 = reach * reach - e.dz * e.dz;  // the reach left in the plane, squared
    if (rho2 <= 0) continue;
    const double rho = std::sqrt(rho2);
    const auto [first, last] = cgCentresWithin(ri - rho, ri + rho, rLo_, hR_, nR_);
    const long base = nR_ * (resolves_[1] ? nTheta_ : 1) * e.index;
    for (long j = first; j <= last; ++j) {
      const double rj = rLo_ + (static_cast<double>(j) + 0.5) * hR_;
      ringWindow(base + j, rj, ri, thetaI, rho2, e.dz, xf);
    }
  }
  return hits_;
}

// The samples t of ring j (at rj) whose in-plane distance from (ri, thetaI) is within sqrt(rho2):
// rj^2 + ri^2 - 2 rj ri cos(theta_t - thetaI) <= rho2.
void CgCylinder::ringWindow(long base, double rj, double ri, double thetaI, double rho2, double dz,
                            const Vec3& xf) const {
  const long j = base % nR_, n = samples(j);
  const double h = thetaSpan_ / static_cast<double>(n);
  const double cosMin = ri > 0 ? (rj * rj + ri * ri - rho2) / (2 * rj * ri) : -2.0;
  if (cosMin > 1) return;
  const long stride = resolves_[1] ? nR_ : 0;  // theta averaged: every sample of the ring is the one point
  const double ch = std::cos(h), sh = std::sin(h);
  auto visit = [&](long tFirst, long tLast) {
    const double angle = thetaLo_ + (static_cast<double>(tFirst) + 0.5) * h;
    double c = std::cos(angle), s = std::sin(angle);
    for (long t = tFirst; t <= tLast; ++t) {
      const double dx = rj * c - xf[0], dy = rj * s - xf[1];
      hits_.push_back({base + stride * t, {dx, dy, dz}, dx * dx + dy * dy + dz * dz, c, s});
      const double next = c * ch - s * sh;
      s = s * ch + c * sh, c = next;
    }
  };
  if (cosMin <= -1) {
    visit(0, n - 1);
    return;
  }
  const double half = std::acos(cosMin);
  const double lo = (thetaI - half - thetaLo_) / h - 0.5, hi = (thetaI + half - thetaLo_) / h - 0.5;
  // The particle's theta and its images a turn either way (the window is narrower than a turn): across theta = 0
  // on a full turn, and from beyond either end of a sector.
  const double turn = kTurn / h;
  for (const double shift : {-turn, 0.0, turn}) {
    const long tFirst = std::max(0L, static_cast<long>(std::ceil(lo + shift)));
    const long tLast = std::min(n - 1, static_cast<long>(std::floor(hi + shift)));
    if (tLast >= tFirst) visit(tFirst, tLast);
  }
}

void CgCylinder::finishSums(const CgLayout& layout, std::vector<double>& sums, double weight) const {
  const int stride = layout.stride();
  std::vector<int> vectors, tensors;
  for (CgSum v : {CgSum::Momentum, CgSum::BoundaryForce, CgSum::MassGradient})
    if (layout.has(v)) vectors.push_back(layout.offset(v));
  for (CgSum t : {CgSum::MomentumFlux, CgSum::ContactStress, CgSum::MomentumGradient, CgSum::Fabric})
    if (layout.has(t)) tensors.push_back(layout.offset(t));
  const double hTheta = thetaSpan_ / static_cast<double>(nTheta_);
  for (std::size_t k = 0; k < measure_.size(); ++k) {
    double* b = sums.data() + static_cast<long>(k) * stride;
    const double scale = 1 / (weight * measure_[k]);
    for (int i = 0; i < stride; ++i) b[i] *= scale;
    if (!resolves_[1]) continue;  // already in each sample's (or particle's) basis
    const long t = (static_cast<long>(k) / nR_) % nTheta_;
    const double angle = thetaLo_ + (static_cast<double>(t) + 0.5) * hTheta, c = std::cos(angle), s = std::sin(angle);
    for (int o : vectors) cgToLocal(c, s, b + o, b + o);
    for (int o : tensors) cgTensorToLocal(c, s, b + o);
  }
}

}  // namespace dpm
