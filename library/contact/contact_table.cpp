#include "contact/contact_table.hpp"

#include <map>
#include <optional>

#include "contact/slots.hpp"
#include "core/diagnostics.hpp"
#include "registry/factory.hpp"

namespace dpm {
namespace {

std::string slotNames(const Params& entry) {
  return entry.section("normal").type + (entry.has("tangential") ? " + " + entry.section("tangential").type : "");
}

PairLaw resolve(const Params& entry, BuildContext& context) {
  PairLaw law;
  Factory<NormalSlot>::make(entry.section("normal"), context)->configure(law);
  if (entry.has("tangential")) Factory<TangentialSlot>::make(entry.section("tangential"), context)->configure(law);
  return law;
}

double harmonic(double a, double b) { return a + b > 0 ? 2 * a * b / (a + b) : 0; }

PairLaw mix(const PairLaw& a, const PairLaw& b) {
  PairLaw m;
  m.normalStiffness = harmonic(a.normalStiffness, b.normalStiffness);
  m.normalDamping = harmonic(a.normalDamping, b.normalDamping);
  m.tangentialStiffness = harmonic(a.tangentialStiffness, b.tangentialStiffness);
  m.friction = harmonic(a.friction, b.friction);
  m.hasTangential = a.hasTangential && b.hasTangential;
  return m;
}

}  // namespace

ContactTable ContactTable::build(const ParamsList& laws, const SpeciesTable& species,
                                 const std::vector<std::pair<int, int>>& needed, BuildContext& context,
                                 std::vector<std::string>& notes) {
  Diagnostics errors;
  std::map<std::pair<int, int>, PairLaw> listed;
  std::map<std::pair<int, int>, SourceLocation> listedAt;
  std::map<std::pair<int, int>, std::string> listedSlots;
  std::optional<PairLaw> fallback;
  std::string fallbackSlots;
  SourceLocation fallbackAt;
  for (const auto& entry : laws) {
    if (!entry.has("species")) {
      if (fallback) {
        errors.error(entry.where, "a second default contact law (without 'species'); the first is at line " +
                                      std::to_string(fallbackAt.line));
        continue;
      }
      fallback = resolve(entry, context);
      fallbackSlots = slotNames(entry);
      fallbackAt = entry.where;
      continue;
    }
    const auto& names = entry.strings("species");
    int a = species.index(names[0]), b = species.index(names[1]);
    if (a > b) std::swap(a, b);
    if (listedAt.count({a, b})) {
      errors.error(entry.whereOf("species"), "the contact law for (" + names[0] + ", " + names[1] +
                                                 ") is given twice (first at line " +
                                                 std::to_string(listedAt[{a, b}].line) + ")");
      continue;
    }
    listed[{a, b}] = resolve(entry, context);
    listedSlots[{a, b}] = slotNames(entry);
    listedAt[{a, b}] = entry.whereOf("species");
  }

  ContactTable table;
  table.n_ = species.size();
  table.laws_.assign(static_cast<std::size_t>(table.n_ * table.n_), PairLaw{});
  for (auto [a, b] : needed) {
    if (a > b) std::swap(a, b);
    PairLaw law;
    const std::string pair = "contact " + species[a].name + "-" + species[b].name + ": ";
    if (const auto it = listed.find({a, b}); it != listed.end()) {
      law = it->second;
      notes.push_back(pair + listedSlots[{a, b}]);
    } else if (fallback) {
      law = *fallback;
      notes.push_back(pair + fallbackSlots + " (the default law)");
    } else if (listed.count({a, a}) && listed.count({b, b})) {
      law = mix(listed[{a, a}], listed[{b, b}]);
      notes.push_back(pair + "harmonic mean of the " + species[a].name + "-" + species[a].name + " and " +
                      species[b].name + "-" + species[b].name + " laws");
    } else {
      const SourceLocation at = laws.empty() ? species[a].where : laws.front().where;
      errors.error(at, "no contact law for species (" + species[a].name + ", " + species[b].name +
                           "), which can touch; list it in 'contact_laws', give a law without 'species' as "
                           "the default, or give laws for (" + species[a].name + ", " + species[a].name +
                           ") and (" + species[b].name + ", " + species[b].name + ") to mix");
      continue;
    }
    table.laws_[static_cast<std::size_t>(a * table.n_ + b)] = law;
    table.laws_[static_cast<std::size_t>(b * table.n_ + a)] = law;
  }
  if (!errors.empty()) throw CaseError(errors);
  return table;
}

}  // namespace dpm
