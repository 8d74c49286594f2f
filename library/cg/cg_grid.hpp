#pragma once
// The grid of a coarse-graining stage: points at the centres of equal cells along each resolved direction,
// the other directions averaged over their extent. A field averaged over x and y is (1 / (Lx Ly)) times the
// one-dimensional kernel in z: exact, and no point along x or y is ever visited. Periodic resolved directions
// wrap the kernel (each particle is also seen from its images one period away).
#include <algorithm>
#include <array>
#include <cmath>
#include <utility>
#include <vector>

#include "core/vec.hpp"

namespace dpm {

// The first and last of `points` cell centres lo + (k + 1/2) h that lie in [from, to] (first > last: none).
inline std::pair<long, long> cgCentresWithin(double from, double to, double lo, double h, long points) {
  return {std::max(0L, static_cast<long>(std::ceil((from - lo) / h - 0.5))),
          std::min(points - 1, static_cast<long>(std::floor((to - lo) / h - 0.5)))};
}

struct CgAxis {
  int axis = 0;             // 0, 1, 2 for x, y, z
  double lo = 0, hi = 0;    // the grid's extent; points at lo + (k + 1/2) h
  long points = 1;
  bool periodic = false;
  double period = 0;        // the domain's length along a periodic axis
  double spacing() const { return (hi - lo) / static_cast<double>(points); }
  double coordinate(long k) const { return lo + (static_cast<double>(k) + 0.5) * spacing(); }
};

class CgGrid {
 public:
  // `averagedLo/Hi`: the extent of the averaged directions (their components only are read). Along a periodic
  // averaged direction a particle's coordinate is wrapped into the period from `periodStart` first (between
  // neighbour-list rebuilds a particle may be up to half the skin beyond a periodic face).
  CgGrid(std::vector<CgAxis> resolved, const Vec3& averagedLo, const Vec3& averagedHi,
         std::array<bool, 3> periodic = {false, false, false}, const Vec3& periodStart = Vec3::Zero(),
         const Vec3& period = Vec3::Zero());

  int dims() const { return static_cast<int>(axes_.size()); }
  const std::vector<CgAxis>& axes() const { return axes_; }
  long points() const { return points_; }
  // The volume one point stands for: its cell in the resolved directions times the averaged extent.
  double cellVolume() const { return cellVolume_; }
  // The product of the averaged directions' lengths (1 with none): every density is divided by it.
  double averagedExtent() const { return averagedExtent_; }
  // Whether x lies within the averaged directions' extent (a particle outside it is not part of the average).
  bool inAveragedRange(const Vec3& x) const;
  // Flat index -> per-axis indices; the first resolved axis runs fastest (VTK's order).
  std::array<long, 3> indices(long flat) const;

  // f(flat, d, r2) for every point within `reach` of x in the resolved directions (of its bounding box), d[a] =
  // point - x along the a-th resolved axis (x or one of its periodic images), r2 = |d|^2; f(0, d, 0) once with
  // no resolved direction.
  template <class F>
  void forEachNear(const Vec3& x, double reach, F&& f) const {
    forEachNearSpan(x, x, reach, [&](long flat, const double* d) {
      double r2 = 0;
      for (int k = 0; k < dims(); ++k) r2 += d[k] * d[k];
      f(flat, d, r2);
    });
  }
  // The same for the points within `reach` of the segment from a to b (of its bounding box), with
  // d[a] = (start of the segment's image) - point: the p of CgKernel::lineIntegral.
  template <class F>
  void forEachNearSegment(const Vec3& a, const Vec3& b, double reach, F&& f) const {
    forEachNearSpan(a, b, reach, [&](long flat, const double* d) {
      double p[3];
      for (int k = 0; k < dims(); ++k) p[k] = -d[k];
      f(flat, p);
    });
  }

 private:
  struct Entry {
    long index;
    double offset;  // point - (image of) the span's start
  };
  void collect(int k, double start, double end, double reach) const;
  template <class F>
  void forEachNearSpan(const Vec3& a, const Vec3& b, double reach, F&& f) const {
    double d[3] = {0, 0, 0};
    if (axes_.empty()) {
      f(0L, static_cast<const double*>(d));
      return;
    }
    for (int k = 0; k < dims(); ++k) {
      const int ax = axes_[static_cast<std::size_t>(k)].axis;
      collect(k, a[ax], b[ax], reach);
    }
    const std::vector<Entry>& l0 = scratch_[0];
    const std::vector<Entry>& l1 = dims() > 1 ? scratch_[1] : single_;
    const std::vector<Entry>& l2 = dims() > 2 ? scratch_[2] : single_;
    const long n0 = axes_[0].points, n1 = dims() > 1 ? axes_[1].points : 1;
    for (const Entry& e2 : l2) {
      d[2] = e2.offset;
      for (const Entry& e1 : l1) {
        d[1] = e1.offset;
        const long base = n0 * (e1.index + n1 * e2.index);
        for (const Entry& e0 : l0) {
          d[0] = e0.offset;
          f(base + e0.index, static_cast<const double*>(d));
        }
      }
    }
  }
  std::vector<CgAxis> axes_;
  Vec3 averagedLo_, averagedHi_;
  std::array<bool, 3> averaged_{{true, true, true}};
  std::array<bool, 3> periodic_{{false, false, false}};
  Vec3 periodStart_, period_;
  long points_ = 1;
  double cellVolume_ = 1, averagedExtent_ = 1;
  mutable std::array<std::vector<Entry>, 3> scratch_;
  const std::vector<Entry> single_{{0, 0.0}};  // the one 'point' of a direction that is not resolved
};

}  // namespace dpm
