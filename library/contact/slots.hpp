#pragma once
// Contact-law slots: each slot (normal, tangential, rolling, torsion, adhesion) is a registry kind, and
// each registered type writes its part of the PairLaw of a species pair.
#include "contact/pair_law.hpp"
#include "particles/species.hpp"

namespace dpm {

class Catalog;

struct ContactSlot {
  virtual ~ContactSlot() = default;
  // `a` and `b` are the two species of the pair (material properties such as Young's modulus live there).
  // Throws CaseError when the species lack what the slot needs.
  virtual void configure(PairLaw& law, const Species& a, const Species& b) const = 0;
};
struct NormalSlot : ContactSlot {};
struct TangentialSlot : ContactSlot {};
struct RollingSlot : ContactSlot {};
struct TorsionSlot : ContactSlot {};
struct AdhesionSlot : ContactSlot {};

void registerNormalSlots(Catalog& catalog);
void registerTangentialSlots(Catalog& catalog);
void registerResistanceSlots(Catalog& catalog);  // rolling, torsion, adhesion

}  // namespace dpm
