#pragma once
// A scalar or vector that may vary in time, written in the case file as a number or as a muParser
// expression in t (seconds), e.g. "2*pi*min(t/0.1, 1)". Constants are kept as plain numbers, so a
// parameter that does not vary costs nothing to evaluate. An expression may also use the case's named
// parameters (expr/parameters.hpp), read where they live, so that an event changing one changes it here.
#include <array>
#include <memory>
#include <optional>
#include <string>

#include "core/vec.hpp"

namespace dpm {

class Parameters;

class TimeFunction {
 public:
  TimeFunction(double constant = 0) : constant_(constant) {}  // NOLINT: a number is a constant function

  // Parses and test-evaluates at t = 0, with the case's parameters (if any) as variables; the function keeps
  // them alive. On failure returns nullopt and explains in `error`.
  static std::optional<TimeFunction> parse(const std::string& expression, std::string* error,
                                           const std::shared_ptr<Parameters>& parameters = nullptr);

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
