#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "expr/time_function.hpp"

using namespace dpm;

TEST(TimeFunction, ConstantNeedsNoParser) {
  const TimeFunction f(3.5);
  EXPECT_TRUE(f.isConstant());
  EXPECT_EQ(f(0), 3.5);
  EXPECT_EQ(f(100), 3.5);
}

TEST(TimeFunction, RampExpressionInT) {
  std::string error;
  const auto f = TimeFunction::parse("2*pi*min(t/0.1, 1)", &error);
  ASSERT_TRUE(f) << error;
  EXPECT_FALSE(f->isConstant());
  EXPECT_DOUBLE_EQ((*f)(0), 0);
  EXPECT_DOUBLE_EQ((*f)(0.05), std::numbers::pi);
  EXPECT_DOUBLE_EQ((*f)(1.0), 2 * std::numbers::pi);
}

TEST(TimeFunction, CopiesEvaluateIndependently) {
  // The parser reads t by address; a copy must still see its own time.
  std::string error;
  auto f = TimeFunction::parse("sin(t)", &error);
  ASSERT_TRUE(f);
  const TimeFunction copy = *f;
  EXPECT_DOUBLE_EQ(copy(std::numbers::pi / 2), 1.0);
  EXPECT_NEAR((*f)(0), 0.0, 1e-15);
}

TEST(TimeFunction, MalformedExpressionExplains) {
  std::string error;
  EXPECT_FALSE(TimeFunction::parse("2*pi*min(t/0.1", &error));
  EXPECT_NE(error.find("malformed expression '2*pi*min(t/0.1'"), std::string::npos) << error;
}

TEST(TimeFunction, UnknownVariableNamesWhatIsAllowed) {
  std::string error;
  EXPECT_FALSE(TimeFunction::parse("3*x", &error));
  EXPECT_NE(error.find("'t'"), std::string::npos) << error;
}

TEST(TimeFunction, NonFiniteAtStartIsRefused) {
  std::string error;
  EXPECT_FALSE(TimeFunction::parse("1/t", &error));
  EXPECT_NE(error.find("not finite"), std::string::npos) << error;
}

TEST(TimeVector, EvaluatesComponents) {
  std::string error;
  const TimeVector v({TimeFunction(1.0), *TimeFunction::parse("2*t", &error), TimeFunction(-3.0)});
  EXPECT_FALSE(v.isConstant());
  EXPECT_EQ(v(2.0), Vec3(1, 4, -3));
}
