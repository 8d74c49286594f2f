#pragma once
// Small text helpers used by messages: did-you-mean suggestions and lists.
#include <string>
#include <vector>

#include "core/vec.hpp"

namespace dpm {

// Edit distance (insertions, deletions, substitutions, adjacent transpositions).
int editDistance(const std::string& a, const std::string& b);

// The closest candidate to `word`, or "" when none is close enough to be a plausible typo.
std::string closestMatch(const std::string& word, const std::vector<std::string>& candidates);

// "a, b, c" with each item in single quotes.
std::string quotedList(const std::vector<std::string>& items);

std::string trim(const std::string& s);

// A number as a person would write it in a message: "0.001", "5.1e-05".
std::string formatNumber(double v);
// A vector as "(x, y, z)", each component by formatNumber.
std::string formatVector(const Vec3& v);

}  // namespace dpm
