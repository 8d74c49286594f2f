#pragma once
// A scalar or vector that may vary in time, written in the case file as a number or as a muParser
// expression in t (seconds), e.g. "2*pi*min(t/0.1, 1)". Constants are kept as plain numbers, so a
// parameter that does not vary costs nothing to evaluate.
#include <array>
#include <memory>
#include <optional>
#include <string>

#include "core/vec.hpp"

namespace dpm {

class TimeFunction {
 public:
  TimeFunction(double constant = 0) : constant_(constant) {}  // NOLINT: a number is a constant function

  // Parses and test-evaluates at t = 0. On failure returns nullopt and explains in `error`.
  static std::optional<TimeFunction> parse(const std::string& expression, std::string* error);

  double operator()(double t) const;
  bool isConstant() const { return !compiled_; }
  const std::string& text() const { return text_; }

 private:
  struct Compiled;
  double constant_ = 0;
  std::string text_;
  std::shared_ptr<Compiled> compiled_;
};

class TimeVector {
 public:
  TimeVector() = default;
  explicit TimeVector(std::array<TimeFunction, 3> components) : c_(std::move(components)) {}
  Vec3 operator()(double t) const { return {c_[0](t), c_[1](t), c_[2](t)}; }
  bool isConstant() const { return c_[0].isConstant() && c_[1].isConstant() && c_[2].isConstant(); }

 private:
  std::array<TimeFunction, 3> c_{};
};

}  // namespace dpm
