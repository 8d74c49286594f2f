#pragma once
// The regular expression of a quantity written as text, "<number> [unit]", for the JSON Schema: it accepts a
// unit only when it has the declared dimension, so that an editor flags "2 mm" given for a density. Generated
// from the parser's units table (core/units), never written by hand.
//
// What it accepts, compared with parseNumberWithUnit:
// - A unit of one or two factors (a symbol with an optional exponent from -3 to 3; two factors separated by
//   spaces, '*' or '.', or divided by '/') is accepted exactly when the parser gives it this dimension.
// - A unit of three or more factors ("N m s/rad") is accepted when its symbols are known and its syntax is
//   right, whatever its dimension: a regular expression cannot add up exponents over any number of factors
//   in a pattern of sensible size, and refusing them would flag correct cases. dpmapp checks their dimension.
// - One- or two-factor units with other exponents ("m^4/m^3", "m^02"), and hexadecimal numbers, are
//   refused, though the parser reads them.
// - The sign rule below is exact for a lower bound of zero, because every unit's factor to SI is positive.
//   Other bounds of a value written with a unit are left to dpmapp.
#include <string>

#include "core/units.hpp"

namespace dpm {

enum class SignRule {
  Any,
  NonNegative,  // >= 0
  Positive,     // > 0
};

// An ECMAScript regular expression (as JSON Schema's "pattern" takes it), anchored at both ends.
std::string quantityPattern(const Dimension& dimension, SignRule sign);

}  // namespace dpm
