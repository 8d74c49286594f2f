#pragma once
// E[r^3] of a radius density by Simpson's rule: a reference for the size distributions' closed forms that does
// not share their algebra (tests of the distributions and of volume-fraction mixtures use it).
#include <functional>

namespace dpm::test {

// E[r^3] of the density `pdf` (unnormalised) on [lo, hi], Simpson's rule with 20,000 intervals (relative error
// far below 1e-9 for the smooth densities of the tests).
inline double meanRadiusCubed(const std::function<double(double)>& pdf, double lo, double hi) {
  constexpr int n = 20000;
  const double h = (hi - lo) / n;
  double mass = 0, third = 0;
  for (int k = 0; k <= n; ++k) {
    const double r = lo + k * h, w = (k == 0 || k == n) ? 1 : (k % 2 ? 4 : 2);
    mass += w * pdf(r);
    third += w * pdf(r) * r * r * r;
  }
  return third / mass;
}

}  // namespace dpm::test
