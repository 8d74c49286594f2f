#pragma once
// The geometry of cylindrical coarse-graining (coordinates: cylindrical; docs/coarse-graining.md). Every field is
// the Cartesian coarse-graining (the kernel of the Cartesian distance, cg_kernel.hpp) with its vectors and
// tensors in the local basis (e_r, e_theta, e_z) of the point where it is evaluated:
//   theta resolved (none: r-theta-z; z: r-theta, the in-plane kernel / the z range's length): at the grid points,
//       summed in the frame's components and rotated into each point's basis when a frame closes;
//   theta averaged (theta: r-z; theta_z: r): the mean over samples of each ring (r, z) every reach / 8 of arc
//       (at least 16 per ring), each sample's contribution rotated into its own basis as it is summed;
//   r and theta averaged (r_theta: z; r_theta_z: nothing resolved): the kernel in z divided by the annular
//       sector's area (and the z range's length), as a Cartesian average; components in each particle's basis
//       (each contact's at its contact point).
// The support search visits only the points (samples) whose Cartesian distance can be within the kernel's
// reach: z within reach, r within the reach left in the plane, theta within the angle that reach subtends.
#include <cstddef>
#include <vector>

#include "cg/cg_grid.hpp"
#include "cg/cg_settings.hpp"

namespace dpm {

class CgLayout;

// The cylinder's frame: (X, Y, z) along e1 (theta = 0), e2 = axis x e1 and the axis, from the axis point.
struct CgCylinderFrame {
  Vec3 point, e1, e2, axis;
  explicit CgCylinderFrame(const CgSettings& s);
  Vec3 toFrame(const Vec3& x) const;     // a position's frame coordinates
  Vec3 components(const Vec3& v) const;  // a vector's components along e1, e2, axis
  Vec3 position(double r, double theta, double z) const;
};

// The (r, theta, z) grid of a cylindrical stage: CgGrid's axes 0, 1, 2 are r, theta and z (the resolved ones).
CgGrid cgCylindricalGrid(const CgSettings& s);
// A point's (r, theta, z): its grid coordinates, the middle of an averaged range.
Vec3 cgCylindricalPoint(const CgSettings& s, const CgGrid& grid, long flat);

// A point (theta resolved) or ring sample (theta averaged) near a position: d = point - position in the frame's
// components (from the position's nearest image along a periodic axis), r2 = |d|^2 (in the plane when z is
// averaged), and the cosine and sine of the point's theta.
struct CgRingHit {
  long flat;
  double d[3];
  double r2, cosine, sine;
};

// (c, s) rotates a vector's frame components into the local basis at theta: (e_r, e_theta, e_z) . w.
inline void cgToLocal(double c, double s, const double* w, double* out) {
  const double x = w[0], y = w[1];
  out[0] = c * x + s * y, out[1] = -s * x + c * y, out[2] = w[2];
}

// The same for a tensor's frame components, in place: T' = R T R^T.
inline void cgTensorToLocal(double c, double s, double* t) {
  for (int b = 0; b < 3; ++b) {
    const double x = t[b], y = t[3 + b];
    t[b] = c * x + s * y, t[3 + b] = -s * x + c * y;
  }
  for (int a = 0; a < 3; ++a) {
    const double x = t[3 * a], y = t[3 * a + 1];
    t[3 * a] = c * x + s * y, t[3 * a + 1] = -s * x + c * y;
  }
}

class CgCylinder {
 public:
  explicit CgCylinder(const CgSettings& s);
  const CgCylinderFrame& frame() const { return frame_; }
  bool resolvesTheta() const { return resolves_[1]; }
  bool resolvesR() const { return resolves_[0]; }
  bool resolvesZ() const { return resolves_[2]; }
  // The kernel's dimensions: 3, or 2 in the plane when z is averaged; 1 (z) or 0 over the annulus.
  int kernelDims() const;
  // The kernel's reach, when it is known (the first sample): the theta-averaged rings' samples follow from it.
  void setReach(double reach);

  // (r, theta in [theta_min, theta_min + 2 pi), z) of a position in frame coordinates.
  Vec3 cylindrical(const Vec3& xf) const;
  // Whether a particle at q = (r, theta, z) is in the averaged ranges: z (wrapped into the period) when z is
  // averaged; r and theta too when r is.
  bool inRange(const Vec3& q) const;
  // The points or samples within `reach` of xf (frame coordinates); valid until the next call. Theta resolved or
  // averaged over samples only (not over the annulus).
  const std::vector<CgRingHit>& near(const Vec3& xf, double reach) const;
  // At a frame's close: each point's sums divided by weight x what it averages (the z range's length, the ring's
  // samples, the sector's area); theta resolved: rotated from the frame's components into the point's basis.
  void finishSums(const CgLayout& layout, std::vector<double>& sums, double weight) const;

 private:
  struct ZEntry {
    long index;
    double dz;
  };
  void ringWindow(long base, double rj, double ri, double thetaI, double rho2, double dz, const Vec3& xf) const;
  long samples(long j) const { return resolves_[1] ? nTheta_ : ringSamples_[static_cast<std::size_t>(j)]; }

  CgCylinderFrame frame_;
  bool resolves_[3] = {false, false, false};
  double rLo_ = 0, rHi_ = 0, hR_ = 1, thetaLo_ = 0, thetaSpan_ = 0, zLo_ = 0, zHi_ = 0, hZ_ = 1;
  long nR_ = 1, nTheta_ = 1, nZ_ = 1;
  bool periodic_ = false;
  double period_ = 0, periodStart_ = 0;
  std::vector<long> ringSamples_;  // theta averaged: samples per ring
  std::vector<double> measure_;    // per point: what its sums are divided by
  mutable std::vector<CgRingHit> hits_;
  mutable std::vector<ZEntry> z_;
};

}  // namespace dpm
