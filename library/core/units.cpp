#include "core/units.hpp"

#include <cctype>
#include <cmath>
#include <cstdlib>
#include <map>
#include <numbers>

#include "core/text.hpp"

namespace dpm {

std::string Dimension::siUnit() const {
  std::string out;
  auto add = [&](const char* symbol, int exponent) {
    if (exponent == 0) return;
    if (!out.empty()) out += " ";
    out += symbol;
    if (exponent != 1) out += "^" + std::to_string(exponent);
  };
  add("kg", mass);
  add("m", length);
  add("s", time);
  add("rad", angle);
  return out.empty() ? "1" : out;
}

const std::map<std::string, Quantity>& knownUnits() {
  static const std::map<std::string, Quantity> table = [] {
    std::map<std::string, Quantity> t;
    const Dimension L = Dimension::Length(), M = Dimension::Mass(), T = Dimension::Time(),
                    A = Dimension::Angle();
    const std::map<std::string, Quantity> prefixable = {
        {"m", {1, L}},
        {"g", {1e-3, M}},
        {"s", {1, T}},
        {"N", {1, Dimension::Force()}},
        {"Pa", {1, Dimension::Pressure()}},
        {"J", {1, L * L * M * T.pow(-2)}},
        {"W", {1, L * L * M * T.pow(-3)}},
        {"Hz", {1, T.pow(-1)}},
    };
    const std::map<std::string, double> prefixes = {{"", 1},     {"G", 1e9},  {"M", 1e6},
                                                    {"k", 1e3},  {"c", 1e-2}, {"m", 1e-3},
                                                    {"u", 1e-6}, {"µ", 1e-6}, {"n", 1e-9}};
    for (const auto& [symbol, q] : prefixable)
      for (const auto& [prefix, factor] : prefixes) t[prefix + symbol] = {q.value * factor, q.dimension};
    t["min"] = {60, T};
    t["h"] = {3600, T};
    t["rad"] = {1, A};
    t["deg"] = {std::numbers::pi / 180, A};
    t["rev"] = {2 * std::numbers::pi, A};
    t["rpm"] = {2 * std::numbers::pi / 60, A * T.pow(-1)};
    t["L"] = {1e-3, L.pow(3)};
    return t;
  }();
  return table;
}

std::optional<Quantity> parseUnit(const std::string& unitText, std::string* error) {
  Quantity result{1, {}};
  const std::string unit = trim(unitText);
  std::size_t i = 0;
  bool divide = false;
  bool expectTerm = true;
  while (i < unit.size()) {
    const char c = unit[i];
    if (c == ' ' || c == '*' || c == '.') {
      ++i;
      continue;
    }
    if (c == '/') {
      if (divide || expectTerm) {
        if (error) *error = "misplaced '/' in unit '" + unit + "'";
        return std::nullopt;
      }
      divide = true;
      expectTerm = true;
      ++i;
      continue;
    }
    std::size_t start = i;
    while (i < unit.size() && (std::isalpha(static_cast<unsigned char>(unit[i])) || (unit[i] & 0x80))) ++i;
    const std::string symbol = unit.substr(start, i - start);
    const auto it = knownUnits().find(symbol);
    if (symbol.empty() || it == knownUnits().end()) {
      if (error) {
        std::vector<std::string> known;
        for (const auto& [name, q] : knownUnits()) known.push_back(name);
        const std::string guess = closestMatch(symbol.empty() ? unit.substr(start) : symbol, known);
        *error = "unknown unit '" + (symbol.empty() ? unit.substr(start) : symbol) + "'" +
                 (guess.empty() ? "" : "; did you mean '" + guess + "'?");
      }
      return std::nullopt;
    }
    int exponent = 1;
    if (i < unit.size() && unit[i] == '^') {
      ++i;
      char* end = nullptr;
      const long e = std::strtol(unit.c_str() + i, &end, 10);
      if (end == unit.c_str() + i) {
        if (error) *error = "missing exponent after '^' in unit '" + unit + "'";
        return std::nullopt;
      }
      if (e < -12 || e > 12) {  // also keeps the cast below from wrapping round
        if (error) *error = "exponent " + std::to_string(e) + " out of range in unit '" + unit + "'";
        return std::nullopt;
      }
      exponent = static_cast<int>(e);
      i = static_cast<std::size_t>(end - unit.c_str());
    }
    if (divide) exponent = -exponent;
    result.value *= std::pow(it->second.value, exponent);
    result.dimension = result.dimension * it->second.dimension.pow(exponent);
    expectTerm = false;
  }
  if (expectTerm) {
    if (error) *error = "incomplete unit '" + unit + "'";
    return std::nullopt;
  }
  return result;
}

std::optional<ParsedNumber> parseNumberWithUnit(const std::string& raw, std::string* error) {
  const std::string text = trim(raw);
  if (text.empty()) {
    if (error) *error = "expected a number, got an empty value";
    return std::nullopt;
  }
  const char* begin = text.c_str();
  char* end = nullptr;
  const double value = std::strtod(begin, &end);
  if (end == begin) {
    if (error) *error = "expected a number, got '" + text + "'";
    return std::nullopt;
  }
  const std::string rest = trim(std::string(end));
  ParsedNumber out{value, std::nullopt};
  if (!std::isfinite(value)) {
    if (error) *error = "'" + text + "' is not a finite number";
    return std::nullopt;
  }
  if (rest.empty()) return out;
  std::string unitError;
  const auto unit = parseUnit(rest, &unitError);
  if (!unit) {
    if (error) *error = unitError;
    return std::nullopt;
  }
  out.value = value * unit->value;
  out.dimension = unit->dimension;
  return out;
}

}  // namespace dpm
