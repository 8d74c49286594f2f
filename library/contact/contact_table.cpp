#include "contact/contact_table.hpp"

#include <algorithm>
#include <map>
#include <optional>

#include "contact/slots.hpp"
#include "core/diagnostics.hpp"
#include "registry/factory.hpp"

namespace dpm {
namespace {

std::string slotNames(const Params& entry) {
  std::string names = entry.section("normal").type;
  for (const char* slot : {"tangential", "rolling", "torsion", "adhesion"})
    if (entry.has(slot)) names += " + " + entry.section(slot).type;
  return names;
}

PairLaw resolve(const Params& entry, const Species& a, const Species& b, BuildContext& context) {
  PairLaw law;
  Factory<NormalSlot>::make(entry.section("normal"), context)->configure(law, a, b);
  if (entry.has("tangential")) Factory<TangentialSlot>::make(entry.section("tangential"), context)->configure(law, a, b);
  if (entry.has("rolling")) Factory<RollingSlot>::make(entry.section("rolling"), context)->configure(law, a, b);
  if (entry.has("torsion")) Factory<TorsionSlot>::make(entry.section("torsion"), context)->configure(law, a, b);
  if (entry.has("adhesion")) Factory<AdhesionSlot>::make(entry.section("adhesion"), context)->configure(law, a, b);
  return law;
}

double harmonic(double a, double b) { return a + b > 0 ? 2 * a * b / (a + b) : 0; }

// Mixes two laws of the same slot types by the harmonic mean of every coefficient (springs in series);
// nullopt when their slot types differ.
std::optional<PairLaw> mix(const PairLaw& a, const PairLaw& b) {
  if (a.normal != b.normal || a.tangential != b.tangential || a.rolling != b.rolling || a.torsion != b.torsion ||
      a.adhesion != b.adhesion || a.perReducedMass != b.perReducedMass)
    return std::nullopt;
  PairLaw m = a;
  for (double PairLaw::*field :
       {&PairLaw::normalStiffness, &PairLaw::normalDamping, &PairLaw::effectiveModulus, &PairLaw::tsujiAlpha,
        &PairLaw::designSpeed, &PairLaw::tangentialStiffness, &PairLaw::effectiveShearModulus, &PairLaw::friction,
        &PairLaw::rollingStiffness, &PairLaw::rollingDamping, &PairLaw::rollingFriction,
        &PairLaw::rollingRegularisation, &PairLaw::torsionStiffness, &PairLaw::torsionDamping,
        &PairLaw::torsionFriction, &PairLaw::adhesionStiffness, &PairLaw::adhesionForce})
    m.*field = harmonic(a.*field, b.*field);
  m.normalForceFloor = std::max(a.normalForceFloor, b.normalForceFloor);  // clamped if either law clamps
  return m;
}

}  // namespace

ContactTable ContactTable::build(const ParamsList& laws, const SpeciesTable& species,
                                 const std::vector<std::pair<int, int>>& needed, BuildContext& context,
                                 std::vector<std::string>& notes) {
  Diagnostics errors;
  std::map<std::pair<int, int>, const Params*> listed;
  std::map<std::pair<int, int>, SourceLocation> listedAt;
  std::map<std::pair<int, int>, std::string> listedSlots;
  const Params* fallback = nullptr;
  std::string fallbackSlots;
  SourceLocation fallbackAt;
  for (const auto& entry : laws) {
    if (!entry.has("species")) {
      if (fallback) {
        errors.error(entry.where, "a second default contact law (without 'species'); the first is at line " +
                                      std::to_string(fallbackAt.line));
        continue;
      }
      fallback = &entry;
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
    listed[{a, b}] = &entry;
    listedSlots[{a, b}] = slotNames(entry);
    listedAt[{a, b}] = entry.whereOf("species");
  }

  ContactTable table;
  table.n_ = species.size();
  table.laws_.assign(static_cast<std::size_t>(table.n_ * table.n_), PairLaw{});
  for (auto [a, b] : needed) {
    if (a > b) std::swap(a, b);
    const std::string pair = "contact " + species[a].name + "-" + species[b].name + ": ";
    try {
      PairLaw law;
      if (const auto it = listed.find({a, b}); it != listed.end()) {
        law = resolve(*it->second, species[a], species[b], context);
        notes.push_back(pair + listedSlots[{a, b}]);
      } else if (fallback) {
        law = resolve(*fallback, species[a], species[b], context);
        notes.push_back(pair + fallbackSlots + " (the default law)");
      } else if (listed.count({a, a}) && listed.count({b, b})) {
        const auto mixed = mix(resolve(*listed[{a, a}], species[a], species[a], context),
                               resolve(*listed[{b, b}], species[b], species[b], context));
        if (!mixed) {
          errors.error(listed[{b, b}]->where, "cannot mix the laws of (" + species[a].name + ", " + species[a].name +
                                                  ") and (" + species[b].name + ", " + species[b].name +
                                                  ") for the unlisted pair: their slot types differ; list (" +
                                                  species[a].name + ", " + species[b].name + ") explicitly");
          continue;
        }
        law = *mixed;
        notes.push_back(pair + "harmonic mean of the " + species[a].name + "-" + species[a].name + " and " +
                        species[b].name + "-" + species[b].name + " laws");
      } else {
        const SourceLocation at = laws.empty() ? species[a].where : laws.front().where;
        // Mixing needs two different species; for a like pair the hint would name the pair twice.
        const std::string mixHint = a == b ? "" : ", or give laws for (" + species[a].name + ", " + species[a].name +
                                                      ") and (" + species[b].name + ", " + species[b].name + ") to mix";
        errors.error(at, "no contact law for species (" + species[a].name + ", " + species[b].name +
                             "), which can touch; list it in 'contact_laws'" + (a == b ? " or" : ",") +
                             " give a law without 'species' as the default" + mixHint);
        continue;
      }
      table.laws_[static_cast<std::size_t>(a * table.n_ + b)] = law;
      table.laws_[static_cast<std::size_t>(b * table.n_ + a)] = law;
    } catch (const CaseError& e) {
      for (const auto& d : e.diagnostics().items()) errors.error(d.where, d.message);
    }
  }
  if (!errors.empty()) throw CaseError(errors);
  return table;
}

}  // namespace dpm
