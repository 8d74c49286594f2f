// The schema's pattern for a quantity written as text must agree with the parser it stands in for
// (params/unit_pattern.hpp says where and why it may differ): generated units, each matched against the
// pattern of every dimension the case language uses, and parsed by parseUnit.
#include <gtest/gtest.h>

#include <algorithm>
#include <regex>
#include <vector>

#include "core/units.hpp"
#include "params/unit_pattern.hpp"

using namespace dpm;

namespace {

struct WrittenUnit {
  std::string text;
  int factors;
  bool exponentsInExactRange;  // every exponent in -3..3 and not 0
};

const std::vector<Dimension>& dimensionsOfTheCaseLanguage() {
  static const std::vector<Dimension> dims = [] {
    const Dimension torque = Dimension::Force() * Dimension::Length();
    return std::vector<Dimension>{Dimension::Length(),          Dimension::Time(),        Dimension::Velocity(),
                                  Dimension::Acceleration(),    Dimension::Density(),     Dimension::Stiffness(),
                                  Dimension::Damping(),         Dimension::Pressure(),    Dimension::Force(),
                                  Dimension::Rate(),            Dimension::AngularVelocity(), Dimension::Angle(),
                                  Dimension::Mass() * Dimension::Time().pow(-1),
                                  torque * Dimension::Angle().pow(-1),
                                  torque * Dimension::Angle().pow(-1) * Dimension::Time()};
  }();
  return dims;
}

// Two symbols of each dimension in the table (its first and last), so every group of symbols takes part.
std::vector<std::string> representativeSymbols() {
  std::vector<std::pair<Dimension, std::vector<std::string>>> groups;
  for (const auto& [symbol, q] : knownUnits()) {
    auto it = std::find_if(groups.begin(), groups.end(), [&](const auto& g) { return g.first == q.dimension; });
    if (it == groups.end()) groups.push_back({q.dimension, {symbol}});
    else it->second.push_back(symbol);
  }
  std::vector<std::string> out;
  for (const auto& [d, symbols] : groups) {
    out.push_back(symbols.front());
    if (symbols.size() > 1) out.push_back(symbols.back());
  }
  return out;
}

std::vector<WrittenUnit> generatedUnits() {
  std::vector<WrittenUnit> units;
  const std::vector<std::pair<std::string, bool>> exponents = {{"", true},   {"^2", true}, {"^-1", true},
                                                                {"^-3", true}, {"^+2", true}, {"^1", true},
                                                                {"^4", false}, {"^0", false}};
  for (const auto& [symbol, q] : knownUnits())
    for (const auto& [e, exact] : exponents) units.push_back({symbol + e, 1, exact});
  const auto symbols = representativeSymbols();
  for (const auto& a : symbols)
    for (const auto& b : symbols) {
      units.push_back({a + " " + b, 2, true});
      units.push_back({a + "*" + b + "^-2", 2, true});
      units.push_back({a + "^2" + b, 2, true});  // no separator needed after an exponent
      units.push_back({a + b, 1, true});         // one symbol for the parser, unknown unless in the table
      units.push_back({a + "/" + b, 2, true});
      units.push_back({a + " / " + b + "^3", 2, true});
      units.push_back({a + "^-1/" + b + "^2", 2, true});
      units.push_back({a + "/" + b + "^5", 2, false});
      units.push_back({a + " " + b + " " + a, 3, true});
      units.push_back({a + " " + b + "/" + a + "^2", 3, true});
    }
  for (const char* malformed : {"/s", "m/", "m//s", "m/s/s", "m^", "m^x", "m ^2", "m2", "1/s", "m^13 m^-12 m"})
    units.push_back({malformed, 1, true});
  return units;
}

}  // namespace

TEST(UnitPattern, AgreesWithTheParserOnGeneratedUnits) {
  const auto units = generatedUnits();
  for (const Dimension& d : dimensionsOfTheCaseLanguage()) {
    const std::regex pattern(quantityPattern(d, SignRule::Any));
    for (const auto& u : units) {
      std::string error;
      const auto parsed = parseUnit(u.text, &error);
      const bool matches = std::regex_match("2 " + u.text, pattern);
      if (u.factors >= 3) {
        // Dimension left to dpmapp: the pattern takes any well-formed unit of known symbols.
        EXPECT_EQ(matches, parsed.has_value()) << "'" << u.text << "' for " << d.siUnit() << ": " << error;
      } else if (u.exponentsInExactRange) {
        EXPECT_EQ(matches, parsed && parsed->dimension == d) << "'" << u.text << "' for " << d.siUnit();
      } else if (matches) {
        EXPECT_TRUE(parsed && parsed->dimension == d) << "'" << u.text << "' for " << d.siUnit();
      }
    }
  }
}

TEST(UnitPattern, TakesTheNumberAsTheParserDoes) {
  const std::regex length(quantityPattern(Dimension::Length(), SignRule::Any));
  for (const char* ok : {"2", "2 mm", "2mm", "+2.5e-3 m", ".5 km", "5. cm", " 1e3 um ", "-4 nm", "2 µm", "3\tm"})
    EXPECT_TRUE(std::regex_match(ok, length)) << ok;
  for (const char* bad : {"", "mm", "2 mm mm", "2 e3 m", "two m", "2,5 m", "inf m", "2 s", "2 Hz", "2 m^2"})
    EXPECT_FALSE(std::regex_match(bad, length)) << bad;
}

TEST(UnitPattern, SignRulesFollowTheLowerBoundOfZero) {
  const std::regex positive(quantityPattern(Dimension::Length(), SignRule::Positive));
  const std::regex nonNegative(quantityPattern(Dimension::Length(), SignRule::NonNegative));
  for (const char* ok : {"1 mm", "0.5 mm", ".5", "1e-3 m", "+2 m", "00.01 m"})
    EXPECT_TRUE(std::regex_match(ok, positive)) << ok;
  for (const char* bad : {"0 mm", "0.0 m", "-1 mm", "0e5 m", "-0.5", "."})
    EXPECT_FALSE(std::regex_match(bad, positive)) << bad;
  for (const char* ok : {"0 mm", "-0 m", "-0.00 m", "3 km"}) EXPECT_TRUE(std::regex_match(ok, nonNegative)) << ok;
  for (const char* bad : {"-1 mm", "-0.001 m", "-.5"}) EXPECT_FALSE(std::regex_match(bad, nonNegative)) << bad;
}
