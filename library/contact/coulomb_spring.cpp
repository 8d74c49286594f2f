// Tangential slot 'linear_coulomb': a linear tangential spring, limited by Coulomb sliding friction.
#include "contact/slots.hpp"
#include "registry/factory.hpp"

namespace dpm {
namespace {

struct LinearCoulomb final : TangentialSlot {
  double stiffness, friction;
  explicit LinearCoulomb(const Params& p) : stiffness(p.real("stiffness")), friction(p.real("friction")) {}
  void configure(PairLaw& law) const override {
    law.tangentialStiffness = stiffness;
    law.friction = friction;
    law.hasTangential = true;
  }
};

}  // namespace

void registerTangentialSlots(Catalog& catalog) {
  catalog.kind("tangential_force", "tangential (friction) force at a contact (a contact-law slot)");
  Spec s("linear_coulomb", "linear tangential spring kt with Coulomb limit |Ft| <= mu |Fn|");
  s.real("stiffness", Dimension::Stiffness(), "tangential spring stiffness kt").in(Range::positive());
  s.real("friction", Dimension::none(), "Coulomb sliding friction coefficient mu").in(Range::nonNegative());
  Factory<TangentialSlot>::add(catalog, "tangential_force", std::move(s), [](const Params& p, BuildContext&) {
    return std::make_unique<LinearCoulomb>(p);
  });
}

}  // namespace dpm
