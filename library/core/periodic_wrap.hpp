#pragma once
// A coordinate along a periodic axis brought into its period [start, start + length).
#include <cmath>

namespace dpm {

inline double wrapIntoPeriod(double x, double start, double length) {
  x -= std::floor((x - start) / length) * length;
  return x >= start + length ? start : x;  // the floor's round-off just below an image of start
}

}  // namespace dpm
