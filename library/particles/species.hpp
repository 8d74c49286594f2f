#pragma once
// A species is a material: what particles (and walls) of that name are made of.
#include <string>
#include <vector>

#include "core/location.hpp"

namespace dpm {

struct Species {
  std::string name;
  double density = 0;  // kg/m^3
  SourceLocation where;
};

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
