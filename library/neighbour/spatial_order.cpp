#include "neighbour/spatial_order.hpp"

#include <algorithm>
#include <cmath>

namespace dpm {

// A counting sort over the cells: two passes, and besides the order only one counter per cell. The cells
// are enlarged where needed so that there are not many more than particles (a sparse scene in a large
// domain), which bounds that memory by about 4 bytes per particle.
std::vector<std::uint32_t> cellOrder(const Vec3* position, std::size_t n, const Box& domain, double cellSize) {
  const Vec3 size = domain.size();
  cellSize = std::max(cellSize, std::cbrt(size.prod() / static_cast<double>(std::max<std::size_t>(n, 1))));
  std::size_t cells[3];
  for (int a = 0; a < 3; ++a)
    cells[a] = static_cast<std::size_t>(std::clamp(std::ceil(size[a] / cellSize), 1.0, static_cast<double>(n) + 1));
  const auto cellOf = [&](const Vec3& x) {
    std::size_t c[3];
    for (int a = 0; a < 3; ++a) {
      const double s = std::floor((x[a] - domain.min[a]) / size[a] * static_cast<double>(cells[a]));
      // (outside the domain: the border cell; not a number: the first)
      c[a] = static_cast<std::size_t>(std::clamp(s > 0 ? s : 0.0, 0.0, static_cast<double>(cells[a] - 1)));
    }
    return (c[2] * cells[1] + c[1]) * cells[0] + c[0];
  };
  std::vector<std::uint32_t> start(cells[0] * cells[1] * cells[2] + 1, 0);
  for (std::size_t i = 0; i < n; ++i) ++start[cellOf(position[i]) + 1];
  for (std::size_t c = 1; c < start.size(); ++c) start[c] += start[c - 1];
  std::vector<std::uint32_t> order(n);
  for (std::size_t i = 0; i < n; ++i) order[start[cellOf(position[i])]++] = static_cast<std::uint32_t>(i);
  return order;
}

}  // namespace dpm
