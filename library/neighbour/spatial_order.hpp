#pragma once
// An order of the owned particles by the cells of a grid over the domain (row-major: x fastest), so that
// particles near in space are near in memory and the pair loop finds its partners in cache. The order
// depends only on the positions (and, within a cell, on the current order), never on the past.
#include <cstdint>
#include <vector>

#include "core/box.hpp"
#include "core/vec.hpp"

namespace dpm {

// `cellSize` > 0; positions outside the domain count in its border cells.
std::vector<std::uint32_t> cellOrder(const Vec3* position, std::size_t n, const Box& domain, double cellSize);

}  // namespace dpm
