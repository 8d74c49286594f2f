#pragma once
// Linked cells: bins particles (owned and ghosts) into cubic cells at least as wide as the largest
// interaction range, then visits each pair of particles in the same or adjacent cells once.
#include <algorithm>
#include <vector>

#include "core/vec.hpp"

namespace dpm {

class LinkedCells {
 public:
  // Bins `positions`; `range` is the largest centre distance at which two particles can touch.
  void build(const std::vector<Vec3>& positions, double range);

  // Calls visit(i, j) once for every pair in the same or neighbouring cells (i != j).
  template <class Visit>
  void forEachPair(Visit&& visit) const;

  // Calls visit(j) for every particle j in the cell of x and its 26 neighbours (x may lie outside the grid).
  template <class Visit>
  void forEachNear(const Vec3& x, Visit&& visit) const;

  int cellCount() const { return nx_ * ny_ * nz_; }

 private:
  int cellIndex(int x, int y, int z) const { return x + nx_ * (y + ny_ * z); }
  int clampedCell(double coordinate, int axis) const;
  Vec3 origin_ = Vec3::Zero();
  double inverseWidth_[3] = {0, 0, 0};
  int nx_ = 1, ny_ = 1, nz_ = 1;
  std::vector<int> cellStart_;  // particles of cell c are sorted_[cellStart_[c] .. cellStart_[c+1])
  std::vector<int> sorted_;
};

template <class Visit>
void LinkedCells::forEachPair(Visit&& visit) const {
  // Half of the 26 neighbours, so that each pair of cells is visited once.
  static constexpr int half[13][3] = {{1, 0, 0},  {-1, 1, 0}, {0, 1, 0},  {1, 1, 0},  {-1, -1, 1},
                                      {0, -1, 1}, {1, -1, 1}, {-1, 0, 1}, {0, 0, 1},  {1, 0, 1},
                                      {-1, 1, 1}, {0, 1, 1},  {1, 1, 1}};
  for (int z = 0; z < nz_; ++z)
    for (int y = 0; y < ny_; ++y)
      for (int x = 0; x < nx_; ++x) {
        const int c = cellIndex(x, y, z);
        const int begin = cellStart_[c], end = cellStart_[c + 1];
        for (int a = begin; a < end; ++a)
          for (int b = a + 1; b < end; ++b) visit(sorted_[a], sorted_[b]);
        for (const auto& o : half) {
          const int X = x + o[0], Y = y + o[1], Z = z + o[2];
          if (X < 0 || Y < 0 || Z < 0 || X >= nx_ || Y >= ny_ || Z >= nz_) continue;
          const int d = cellIndex(X, Y, Z);
          for (int a = begin; a < end; ++a)
            for (int b = cellStart_[d]; b < cellStart_[d + 1]; ++b) visit(sorted_[a], sorted_[b]);
        }
      }
}

template <class Visit>
void LinkedCells::forEachNear(const Vec3& x, Visit&& visit) const {
  if (sorted_.empty()) return;
  const int cx = clampedCell(x.x(), 0), cy = clampedCell(x.y(), 1), cz = clampedCell(x.z(), 2);
  for (int z = std::max(cz - 1, 0); z <= std::min(cz + 1, nz_ - 1); ++z)
    for (int y = std::max(cy - 1, 0); y <= std::min(cy + 1, ny_ - 1); ++y)
      for (int xx = std::max(cx - 1, 0); xx <= std::min(cx + 1, nx_ - 1); ++xx) {
        const int c = cellIndex(xx, y, z);
        for (int k = cellStart_[c]; k < cellStart_[c + 1]; ++k) visit(sorted_[k]);
      }
}

}  // namespace dpm
