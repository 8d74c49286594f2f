#pragma once
// A species is a material: what particles (and walls) of that name are made of.
#include <string>
#include <vector>

#include "core/location.hpp"

namespace dpm {

struct Species {
  std::string name;
  double density = 0;        // kg/m^3
  double youngsModulus = 0;  // Pa; 0 when not given (only elastic laws such as Hertz need it)
  double poissonRatio = 0.3;
  bool rigid = false;        // infinitely stiff (a wall material): drops out of E* and G*
  SourceLocation where;

  // The terms of 1/E* and 1/G* that this material contributes (0 when rigid).
  double complianceTerm() const { return rigid ? 0 : (1 - poissonRatio * poissonRatio) / youngsModulus; }
  double shearComplianceTerm() const {
    return rigid ? 0 : (2 - poissonRatio) * 2 * (1 + poissonRatio) / youngsModulus;  // (2 - nu) / G
  }
};

// E* and G* of a pair of materials, for elastic contact laws. Throw CaseError at `where` (naming `law`)
// when a species lacks its Young's modulus or both are rigid.
double effectiveModulus(const Species& a, const Species& b, const SourceLocation& where, const std::string& law);
double effectiveShearModulus(const Species& a, const Species& b, const SourceLocation& where, const std::string& law);

class SpeciesTable {
 public:
  int add(Species s) {
    list_.push_back(std::move(s));
    return static_cast<int>(list_.size()) - 1;
  }
  int index(const std::string& name) const {  // names were checked by validation
    for (std::size_t i = 0; i < list_.size(); ++i)
      if (list_[i].name == name) return static_cast<int>(i);
    return -1;
  }
  const Species& operator[](int i) const { return list_[i]; }
  int size() const { return static_cast<int>(list_.size()); }

 private:
  std::vector<Species> list_;
};

}  // namespace dpm
