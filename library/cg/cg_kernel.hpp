#pragma once
// Coarse-graining kernels phi(r) of the distance r in the resolved directions (D = 0..3 of them), each
// normalised to one over its support in D dimensions, truncation included: a field averaged over the other
// directions is the D-dimensional kernel divided by the averaged extent (cg_grid.hpp), which is exact.
//   gaussian  : exp(-r^2 / 2w^2) - exp(-c^2 / 2w^2) for r < c (default c = 3w): shifted so that it is continuous
//               at the cut-off, so that its gradient is the field's true derivative (a jump at c would leave a
//               surface term out of every gradient: 8% too small in 3-D at c = 3w)
//   lucy      : (1 + 3u)(1 - u)^3, u = r/c, c = the width (Lucy 1977; smooth, C^2 at the cut-off)
//   heaviside : constant on the ball r < c, c = the width (no gradient: the gradient fields refuse it)
namespace dpm {

enum class CgKernelType { Gaussian, Lucy, Heaviside };

class CgKernel {
 public:
  // `width`: the Gaussian's standard deviation or the support radius of the others; `cutoff`: the Gaussian's
  // support radius (ignored by the others, whose support is the width). `dims`: resolved directions, 0..3.
  CgKernel(CgKernelType type, double width, double cutoff, int dims);

  CgKernelType type() const { return type_; }
  int dims() const { return dims_; }
  double width() const { return width_; }
  double cutoff() const { return cutoff_; }
  bool hasGradient() const { return type_ != CgKernelType::Heaviside; }

  // phi at squared distance r2 (0 beyond the cut-off); with no resolved direction, 1.
  double value(double r2) const;
  // (dphi/dr) / r, so that grad phi(x - x_i) = gradientOverR * (x - x_i).
  double gradientOverR(double r2) const;
  // The integral over s in [0, 1] of phi(|p + s b|): the kernel along the segment from p to p + b, both
  // relative to the evaluation point, in the resolved directions (arrays of dims() values).
  double lineIntegral(const double* p, const double* b) const;

 private:
  CgKernelType type_;
  double width_, cutoff_;
  int dims_;
  double norm_ = 1;  // the prefactor that makes the integral one
  double edge_ = 0;  // the Gaussian's value at the cut-off, subtracted
};

}  // namespace dpm
