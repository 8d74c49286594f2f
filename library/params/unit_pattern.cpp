#include "params/unit_pattern.hpp"

#include <algorithm>
#include <vector>

namespace dpm {
namespace {

constexpr int kLargestExactExponent = 3;

// The symbols of one dimension ("m", "mm", "km", ...) as one alternation: any of them gives the same
// dimension, so the patterns below combine these groups rather than single symbols.
struct SymbolGroup {
  Dimension dimension;
  std::string alternation;
};

std::string escaped(const std::string& symbol) {
  std::string out;
  for (const char c : symbol) {
    if (std::string("\\^$.|?*+()[]{}/").find(c) != std::string::npos) out += '\\';
    out += c;
  }
  return out;
}

// Longest symbols first, so that an engine tries "mm" before "m" and backtracks less.
std::string alternationOf(std::vector<std::string> symbols) {
  std::sort(symbols.begin(), symbols.end(), [](const std::string& a, const std::string& b) {
    return a.size() != b.size() ? a.size() > b.size() : a < b;
  });
  std::string out = "(?:";
  for (std::size_t i = 0; i < symbols.size(); ++i) out += (i ? "|" : "") + escaped(symbols[i]);
  return out + ")";
}

std::vector<SymbolGroup> symbolGroups() {
  std::vector<std::pair<Dimension, std::vector<std::string>>> byDimension;
  for (const auto& [symbol, quantity] : knownUnits()) {
    auto it = std::find_if(byDimension.begin(), byDimension.end(),
                           [&](const auto& group) { return group.first == quantity.dimension; });
    if (it == byDimension.end()) {
      byDimension.push_back({quantity.dimension, {}});
      it = byDimension.end() - 1;
    }
    it->second.push_back(symbol);
  }
  std::vector<SymbolGroup> groups;
  for (auto& [dimension, symbols] : byDimension) groups.push_back({dimension, alternationOf(std::move(symbols))});
  return groups;
}

// The parser reads the exponent with strtol, so "^+2" is "^2"; an exponent of 1 may be left out.
std::string exponent(int e) {
  if (e == 1) return "(?:\\^\\+?1)?";
  return e > 0 ? "\\^\\+?" + std::to_string(e) : "\\^-" + std::to_string(-e);
}

// What may follow a factor before the next one: the parser skips spaces, '*' and '.', and needs none after
// an exponent ("m^2s" is m^2 s), but "mm" is one symbol, so after a bare symbol one separator is required.
std::string factorThenSeparator(const std::string& symbols, int e) {
  if (e == 1) return symbols + "(?:\\^\\+?1[ *.]*|[ *.]+)";
  return symbols + exponent(e) + "[ *.]*";
}

const std::string kDivide = "[ *.]*/[ *.]*";

// The units of one or two factors that have the dimension, as alternatives (empty when there are none).
std::vector<std::string> exactUnits(const Dimension& target) {
  std::vector<int> exponents;
  for (int e = 1; e <= kLargestExactExponent; ++e) exponents.insert(exponents.end(), {e, -e});
  const auto groups = symbolGroups();
  std::vector<std::string> alternatives;
  for (const auto& a : groups)
    for (const int ea : exponents) {
      const Dimension first = a.dimension.pow(ea);
      if (first == target) alternatives.push_back(a.alternation + exponent(ea));
      for (const auto& b : groups)
        for (const int eb : exponents) {
          if (first * b.dimension.pow(eb) == target)
            alternatives.push_back(factorThenSeparator(a.alternation, ea) + b.alternation + exponent(eb));
          if (first * b.dimension.pow(-eb) == target)
            alternatives.push_back(a.alternation + exponent(ea) + kDivide + b.alternation + exponent(eb));
        }
    }
  return alternatives;
}

// Any unit of three or more factors made of known symbols, with at most one '/'.
std::string unitsOfThreeOrMoreFactors() {
  std::vector<std::string> symbols;
  for (const auto& [symbol, quantity] : knownUnits()) symbols.push_back(symbol);
  const std::string any = alternationOf(symbols);
  const std::string anyExponent = "(?:\\^[-+]?(?:1[0-2]|\\d))";  // the parser refuses |e| > 12
  const std::string factorSep = "(?:" + any + "(?:" + anyExponent + "[ *.]*|[ *.]+))";
  const std::string last = any + anyExponent + "?";
  const std::string beforeDivide = any + anyExponent + "?" + kDivide;
  return "(?:" + factorSep + "{2,}" + last + "|" + factorSep + "+" + beforeDivide + factorSep + "*" + last + "|" +
         beforeDivide + factorSep + "+" + last + ")";
}

// A decimal number as strtod reads it, restricted by the sign rule.
std::string number(SignRule sign) {
  const std::string exponentPart = "(?:[eE][-+]?\\d+)?";
  switch (sign) {
    case SignRule::Any: return "[-+]?(?:\\d+\\.?\\d*|\\.\\d+)" + exponentPart;
    case SignRule::NonNegative: return "(?:\\+?(?:\\d+\\.?\\d*|\\.\\d+)|-(?:0+\\.?0*|\\.0+))" + exponentPart;
    case SignRule::Positive: return "\\+?(?:\\d*[1-9]\\d*\\.?\\d*|\\d*\\.\\d*[1-9]\\d*)" + exponentPart;
  }
  return {};
}

}  // namespace

std::string quantityPattern(const Dimension& dimension, SignRule sign) {
  std::string units;
  for (const auto& alternative : exactUnits(dimension)) units += alternative + "|";
  units += unitsOfThreeOrMoreFactors();
  // The parser trims " \t\r\n" around the number and the unit (not every space that \s would take).
  return "^[ \\t\\r\\n]*" + number(sign) + "[ \\t\\r\\n]*(?:" + units + ")?[ \\t\\r\\n]*$";
}

}  // namespace dpm
