#pragma once
// The contact law of every species pair that can meet, from the case's `contact_laws` list.
//
// Rule for pairs that are not listed: a law without `species` is the default for every unlisted pair;
// without a default, a pair (a, b) mixes the laws of (a, a) and (b, b) by the harmonic mean of each
// coefficient (springs in series); if one of those is missing too, the case is refused.
#include <string>
#include <utility>
#include <vector>

#include "contact/pair_law.hpp"
#include "params/params.hpp"
#include "particles/species.hpp"

namespace dpm {

class BuildContext;

class ContactTable {
 public:
  ContactTable() = default;
  // `needed` lists the species pairs that can touch (particle-particle and particle-wall).
  // `notes` receives one line per pair saying which law was chosen and why ("listed", "default", "mixed").
  static ContactTable build(const ParamsList& laws, const SpeciesTable& species,
                            const std::vector<std::pair<int, int>>& needed, BuildContext& context,
                            std::vector<std::string>& notes);

  const PairLaw& operator()(int a, int b) const { return laws_[static_cast<std::size_t>(a * n_ + b)]; }
  int speciesCount() const { return n_; }

 private:
  int n_ = 0;
  std::vector<PairLaw> laws_;
};

}  // namespace dpm
