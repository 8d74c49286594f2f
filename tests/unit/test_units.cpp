#include <gtest/gtest.h>

#include <numbers>

#include "core/units.hpp"

using namespace dpm;

TEST(Units, PlainNumberHasNoUnit) {
  const auto n = parseNumberWithUnit("2.5e-3");
  ASSERT_TRUE(n);
  EXPECT_DOUBLE_EQ(n->value, 2.5e-3);
  EXPECT_FALSE(n->dimension);
}

TEST(Units, PrefixedUnitsConvertToSI) {
  EXPECT_DOUBLE_EQ(parseNumberWithUnit("2 mm")->value, 2e-3);
  EXPECT_DOUBLE_EQ(parseNumberWithUnit("2mm")->value, 2e-3);
  EXPECT_DOUBLE_EQ(parseNumberWithUnit("50 GPa")->value, 50e9);
  EXPECT_DOUBLE_EQ(parseNumberWithUnit("3 um")->value, 3e-6);
  EXPECT_DOUBLE_EQ(parseNumberWithUnit("1.5 g")->value, 1.5e-3);
  EXPECT_DOUBLE_EQ(parseNumberWithUnit("2 min")->value, 120);
  EXPECT_DOUBLE_EQ(parseNumberWithUnit("5 ms")->value, 5e-3);
}

TEST(Units, AnglesAndRotationRates) {
  EXPECT_DOUBLE_EQ(parseNumberWithUnit("25 deg")->value, 25 * std::numbers::pi / 180);
  EXPECT_EQ(*parseNumberWithUnit("25 deg")->dimension, Dimension::Angle());
  EXPECT_DOUBLE_EQ(parseNumberWithUnit("30 rpm")->value, std::numbers::pi);
  EXPECT_EQ(*parseNumberWithUnit("30 rpm")->dimension, Dimension::AngularVelocity());
  // rpm is an angular velocity, not a plain frequency: the angle dimension keeps them apart.
  EXPECT_NE(*parseNumberWithUnit("30 rpm")->dimension, *parseNumberWithUnit("30 Hz")->dimension);
}

TEST(Units, CompoundUnits) {
  const auto density = parseNumberWithUnit("2500 kg/m^3");
  EXPECT_DOUBLE_EQ(density->value, 2500);
  EXPECT_EQ(*density->dimension, Dimension::Density());
  EXPECT_DOUBLE_EQ(parseNumberWithUnit("2.5 g/cm^3")->value, 2500);
  EXPECT_EQ(*parseNumberWithUnit("1 N/m")->dimension, Dimension::Stiffness());
  EXPECT_EQ(*parseNumberWithUnit("1 kg/s")->dimension, Dimension::Damping());
  EXPECT_EQ(*parseNumberWithUnit("9.81 m/s^2")->dimension, Dimension::Acceleration());
  EXPECT_EQ(*parseNumberWithUnit("9.81 m s^-2")->dimension, Dimension::Acceleration());
  EXPECT_DOUBLE_EQ(parseNumberWithUnit("36 km/h")->value, 10);
}

TEST(Units, UnknownUnitIsRefusedWithSuggestion) {
  std::string error;
  EXPECT_FALSE(parseNumberWithUnit("2 mmm", &error));
  EXPECT_NE(error.find("unknown unit 'mmm'"), std::string::npos) << error;
  EXPECT_NE(error.find("did you mean"), std::string::npos) << error;
}

TEST(Units, MalformedNumbersAreRefused) {
  std::string error;
  EXPECT_FALSE(parseNumberWithUnit("abc", &error));
  EXPECT_NE(error.find("expected a number"), std::string::npos);
  EXPECT_FALSE(parseNumberWithUnit("", &error));
  EXPECT_FALSE(parseNumberWithUnit("1e999", &error));  // overflow to infinity
  EXPECT_FALSE(parseNumberWithUnit("2 m/", &error));
  EXPECT_FALSE(parseNumberWithUnit("2 m^", &error));
}

TEST(Units, DimensionPrintsAsSI) {
  EXPECT_EQ(Dimension::Density().siUnit(), "kg m^-3");
  EXPECT_EQ(Dimension::none().siUnit(), "1");
  EXPECT_EQ(Dimension::AngularVelocity().siUnit(), "s^-1 rad");
}
