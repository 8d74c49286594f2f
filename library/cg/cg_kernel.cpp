#include "cg/cg_kernel.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace dpm {
namespace {

constexpr double kPi = std::numbers::pi;

// The integral of exp(-r^2 / 2w^2) over the ball r < c in `dims` dimensions: (2 pi w^2)^(D/2) P(D/2, c^2/2w^2),
// P the regularised lower incomplete gamma function, in closed form for D = 1, 2, 3.
double truncatedGaussianMass(double w, double c, int dims) {
  const double q = c / (std::sqrt(2.0) * w);
  switch (dims) {
    case 1: return std::sqrt(2 * kPi) * w * std::erf(q);
    case 2: return 2 * kPi * w * w * (1 - std::exp(-q * q));
    default:
      return std::pow(2 * kPi * w * w, 1.5) * (std::erf(q) - 2 / std::sqrt(kPi) * q * std::exp(-q * q));
  }
}

// The ball's volume in D dimensions: 2c, pi c^2, 4/3 pi c^3.
double ballVolume(double c, int dims) {
  switch (dims) {
    case 1: return 2 * c;
    case 2: return kPi * c * c;
    default: return 4.0 / 3.0 * kPi * c * c * c;
  }
}

// Lucy's prefactor: the integral of (1 + 3u)(1 - u)^3 over the ball is 4c/5, pi c^2/5, 16 pi c^3/105.
double lucyNorm(double c, int dims) {
  switch (dims) {
    case 1: return 5.0 / (4 * c);
    case 2: return 5.0 / (kPi * c * c);
    default: return 105.0 / (16 * kPi * c * c * c);
  }
}

// Lucy's (1 + 3u)(1 - u)^3 = 1 - 6u^2 + 8u^3 - 3u^4 integrated along a line from t0 to t1, u^2 = (d2 + t^2) / c^2
// (t along the line, d2 its squared closest approach): the even powers are polynomials in t, and
// int (d2 + t^2)^(3/2) dt = t (2t^2 + 5 d2) R / 8 + (3 d2^2 / 8) asinh(t / d), R = sqrt(t^2 + d2).
// The two asinh make one logarithm, asinh(t1/d) - asinh(t0/d) = log(g(t1) / g(t0)) with g(t) = t + R, written
// d2 / (R - t) for t < 0 (no cancellation): one log per grid point instead of two asinh and a division.
double lucyAlongLine(double t0, double t1, double d2, double c) {
  const double c2 = c * c;
  const double r0 = std::sqrt(t0 * t0 + d2), r1 = std::sqrt(t1 * t1 + d2);
  const auto polynomial = [&](double t, double r) {
    const double t2 = t * t;
    const double square = d2 * t + t2 * t / 3;                                 // int (d2 + t^2)
    const double fourth = d2 * d2 * t + 2 * d2 * t2 * t / 3 + t2 * t2 * t / 5;  // int (d2 + t^2)^2
    const double cube = t * (2 * t2 + 5 * d2) * r / 8;                         // int (d2 + t^2)^(3/2), less the asinh
    return t - 6 * square / c2 + 8 * cube / (c2 * c) - 3 * fourth / (c2 * c2);
  };
  double integral = polynomial(t1, r1) - polynomial(t0, r0);
  if (d2 > 0) {
    const auto g = [&](double t, double r) { return t >= 0 ? t + r : d2 / (r - t); };
    integral += 3 * d2 * d2 / (c2 * c) * std::log(g(t1, r1) / g(t0, r0));
  }
  return integral;
}

}  // namespace

CgKernel::CgKernel(CgKernelType type, double width, double cutoff, int dims)
    : type_(type), width_(width), cutoff_(type == CgKernelType::Gaussian ? cutoff : width), dims_(dims) {
  if (dims_ == 0) return;
  switch (type_) {
    case CgKernelType::Gaussian:
      edge_ = std::exp(-cutoff_ * cutoff_ / (2 * width_ * width_));
      norm_ = 1 / (truncatedGaussianMass(width_, cutoff_, dims_) - edge_ * ballVolume(cutoff_, dims_));
      break;
    case CgKernelType::Lucy: norm_ = lucyNorm(cutoff_, dims_); break;
    case CgKernelType::Heaviside: norm_ = 1 / ballVolume(cutoff_, dims_); break;
  }
}

double CgKernel::value(double r2) const {
  if (dims_ == 0) return 1;
  if (r2 >= cutoff_ * cutoff_) return 0;
  switch (type_) {
    case CgKernelType::Gaussian: return norm_ * (std::exp(-r2 / (2 * width_ * width_)) - edge_);
    case CgKernelType::Lucy: {
      const double u = std::sqrt(r2) / cutoff_, m = 1 - u;
      return norm_ * (1 + 3 * u) * m * m * m;
    }
    case CgKernelType::Heaviside: break;
  }
  return norm_;
}

double CgKernel::gradientOverR(double r2) const {
  if (dims_ == 0 || r2 >= cutoff_ * cutoff_) return 0;
  switch (type_) {
    case CgKernelType::Gaussian: return -norm_ * std::exp(-r2 / (2 * width_ * width_)) / (width_ * width_);
    case CgKernelType::Lucy: {
      const double m = 1 - std::sqrt(r2) / cutoff_;  // d/dr of (1 + 3u)(1 - u)^3 is -12 u (1 - u)^2 / c
      return -12 * norm_ * m * m / (cutoff_ * cutoff_);
    }
    case CgKernelType::Heaviside: break;
  }
  return 0;
}

double CgKernel::lineIntegral(const double* p, const double* b) const {
  if (dims_ == 0) return 1;
  double pp = 0, pb = 0, bb = 0;
  for (int a = 0; a < dims_; ++a) pp += p[a] * p[a], pb += p[a] * b[a], bb += b[a] * b[a];
  const double c2 = cutoff_ * cutoff_;
  if (bb < 1e-300) return value(pp);
  // |p + s b|^2 = d2 + (s - s0)^2 bb: the segment's closest approach d2 at s0; inside the ball for |s - s0| < h.
  const double s0 = -pb / bb, d2 = std::max(0.0, pp - pb * pb / bb);
  if (d2 >= c2) return 0;
  const double h = std::sqrt((c2 - d2) / bb);
  const double lo = std::max(0.0, s0 - h), hi = std::min(1.0, s0 + h);
  if (hi <= lo) return 0;
  switch (type_) {
    case CgKernelType::Heaviside: return norm_ * (hi - lo);
    case CgKernelType::Gaussian: {
      const double L = std::sqrt(bb), k = L / (std::sqrt(2.0) * width_);
      return norm_ * (std::exp(-d2 / (2 * width_ * width_)) * std::sqrt(kPi) / (2 * k) *
                          (std::erf(k * (hi - s0)) - std::erf(k * (lo - s0))) -
                      edge_ * (hi - lo));
    }
    case CgKernelType::Lucy: break;
  }
  const double L = std::sqrt(bb);  // t = (s - s0) L, ds = dt / L
  return norm_ / L * lucyAlongLine((lo - s0) * L, (hi - s0) * L, d2, cutoff_);
}

}  // namespace dpm
