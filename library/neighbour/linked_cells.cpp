#include "neighbour/linked_cells.hpp"

#include <algorithm>
#include <cmath>

namespace dpm {

int LinkedCells::clampedCell(double coordinate, int axis) const {
  const int dims[3] = {nx_, ny_, nz_};
  const double scaled = (coordinate - origin_[axis]) * inverseWidth_[axis];
  return scaled > 0 ? static_cast<int>(std::min(scaled, static_cast<double>(dims[axis] - 1))) : 0;  // NaN -> 0
}

void LinkedCells::build(const std::vector<Vec3>& positions, double range) {
  const std::size_t n = positions.size();
  Vec3 lo = Vec3::Zero(), hi = Vec3::Zero();
  if (n > 0) {
    lo = hi = positions[0];
    for (const auto& x : positions) {
      lo = lo.cwiseMin(x);
      hi = hi.cwiseMax(x);
    }
  }
  origin_ = lo;
  // Non-finite positions are caught by the engine's check; here they only must not hang or crash.
  const Vec3 extent = (hi - lo).allFinite() ? Vec3(hi - lo) : Vec3::Zero();
  // Cells no narrower than the range; and no more cells than about 8 per particle, so that a single
  // particle far away cannot make the grid huge (it only makes the cells coarser).
  double width = std::max(range, 1e-300);
  const double maxCells = 8.0 * static_cast<double>(n) + 27.0;
  for (;;) {
    double cells = 1;
    for (int a = 0; a < 3; ++a) cells *= std::max(1.0, std::floor(extent[a] / width));
    if (cells <= maxCells) break;
    width *= 1.5;
  }
  int* dims[3] = {&nx_, &ny_, &nz_};
  for (int a = 0; a < 3; ++a) {
    *dims[a] = std::max(1, static_cast<int>(std::floor(extent[a] / width)));
    inverseWidth_[a] = extent[a] > 0 ? *dims[a] / extent[a] : 0;
  }
  std::vector<int> cellOf(n);
  cellStart_.assign(static_cast<std::size_t>(cellCount()) + 1, 0);
  for (std::size_t i = 0; i < n; ++i) {
    int c[3];
    for (int a = 0; a < 3; ++a) c[a] = clampedCell(positions[i][a], a);
    cellOf[i] = cellIndex(c[0], c[1], c[2]);
    ++cellStart_[static_cast<std::size_t>(cellOf[i]) + 1];
  }
  for (int c = 0; c < cellCount(); ++c) cellStart_[c + 1] += cellStart_[c];
  sorted_.resize(n);
  std::vector<int> fill(cellStart_.begin(), cellStart_.end() - 1);
  for (std::size_t i = 0; i < n; ++i) sorted_[static_cast<std::size_t>(fill[cellOf[i]]++)] = static_cast<int>(i);
}

}  // namespace dpm
