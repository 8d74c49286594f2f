#pragma once
// Contact-law slots: each slot (normal, tangential; later rolling, torsion, adhesion) is a registry kind,
// and each registered type writes its part of the PairLaw.
#include "contact/pair_law.hpp"

namespace dpm {

class Catalog;

struct ContactSlot {
  virtual ~ContactSlot() = default;
  virtual void configure(PairLaw& law) const = 0;
};
struct NormalSlot : ContactSlot {};
struct TangentialSlot : ContactSlot {};

void registerNormalSlots(Catalog& catalog);
void registerTangentialSlots(Catalog& catalog);

}  // namespace dpm
