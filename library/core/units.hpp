#pragma once
// Physical units. Case files are SI; a value may carry a unit ("2 mm", "50 GPa", "30 rpm", "25 deg"),
// converted to SI when the case is loaded. Angles are tracked as their own dimension so that "30 rpm"
// is accepted for an angular velocity but refused for a plain frequency.
#include <map>
#include <optional>
#include <string>

namespace dpm {

struct Dimension {
  int length = 0, mass = 0, time = 0, angle = 0;

  bool operator==(const Dimension&) const = default;
  Dimension operator*(const Dimension& o) const {
    return {length + o.length, mass + o.mass, time + o.time, angle + o.angle};
  }
  Dimension pow(int p) const { return {length * p, mass * p, time * p, angle * p}; }
  std::string siUnit() const;  // e.g. "kg m^-3", "rad s^-1", "1" when dimensionless

  static Dimension none() { return {}; }
  static Dimension Length() { return {1, 0, 0, 0}; }
  static Dimension Mass() { return {0, 1, 0, 0}; }
  static Dimension Time() { return {0, 0, 1, 0}; }
  static Dimension Angle() { return {0, 0, 0, 1}; }
  static Dimension Velocity() { return {1, 0, -1, 0}; }
  static Dimension Acceleration() { return {1, 0, -2, 0}; }
  static Dimension AngularVelocity() { return {0, 0, -1, 1}; }
  static Dimension Density() { return {-3, 1, 0, 0}; }
  static Dimension Stiffness() { return {0, 1, -2, 0}; }  // N/m
  static Dimension Damping() { return {0, 1, -1, 0}; }    // N s/m = kg/s
  static Dimension Pressure() { return {-1, 1, -2, 0}; }
  static Dimension Force() { return {1, 1, -2, 0}; }
  static Dimension Rate() { return {0, 0, -1, 0}; }
};

struct Quantity {
  double value = 0;  // in SI
  Dimension dimension;
};

// Every unit symbol the parser knows ("mm", "kPa", "rpm", ...) with its factor to SI and its dimension. The
// JSON Schema builds its unit patterns from this table, so that the schema and the parser agree.
const std::map<std::string, Quantity>& knownUnits();

// Parses a unit expression such as "mm", "kg/m^3", "N/m", "m s^-2", "rpm". Returns nullopt if unknown;
// `error` then says which symbol was not understood.
std::optional<Quantity> parseUnit(const std::string& unit, std::string* error = nullptr);

// Parses "<number> [unit]". A bare number has no unit (nullopt dimension means "SI, as declared").
struct ParsedNumber {
  double value = 0;                     // converted to SI
  std::optional<Dimension> dimension;   // set when a unit was written
};
std::optional<ParsedNumber> parseNumberWithUnit(const std::string& text, std::string* error = nullptr);

}  // namespace dpm
