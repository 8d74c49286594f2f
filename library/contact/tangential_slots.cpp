// Tangential slots: 'linear_coulomb' (a linear spring with a Coulomb limit) and 'mindlin' (Mindlin's
// no-slip stiffness 8 G* sqrt(R* overlap) with a Coulomb limit; G* from the species).
#include "contact/slots.hpp"
#include "core/diagnostics.hpp"
#include "registry/factory.hpp"

namespace dpm {
namespace {

struct LinearCoulomb final : TangentialSlot {
  double stiffness, friction;
  explicit LinearCoulomb(const Params& p) : stiffness(p.real("stiffness")), friction(p.real("friction")) {}
  void configure(PairLaw& law, const Species&, const Species&) const override {
    law.tangential = TangentialModel::LinearCoulomb;
    law.tangentialStiffness = stiffness;
    law.friction = friction;
  }
};

struct Mindlin final : TangentialSlot {
  double friction;
  SourceLocation where;
  explicit Mindlin(const Params& p) : friction(p.real("friction")), where(p.where) {}
  void configure(PairLaw& law, const Species& a, const Species& b) const override {
    law.tangential = TangentialModel::Mindlin;
    law.effectiveShearModulus = effectiveShearModulus(a, b, where, "Mindlin");
    law.friction = friction;
  }
};

}  // namespace

void registerTangentialSlots(Catalog& catalog) {
  catalog.kind("tangential_force", "tangential (friction) force at a contact (a contact-law slot)");
  {
    Spec s("linear_coulomb", "linear tangential spring kt with Coulomb limit |Ft| <= mu |Fn|");
    s.real("stiffness", Dimension::Stiffness(), "tangential spring stiffness kt").in(Range::positive());
    s.real("friction", Dimension::none(), "Coulomb sliding friction coefficient mu").in(Range::nonNegative());
    Factory<TangentialSlot>::add(catalog, "tangential_force", std::move(s), [](const Params& p, BuildContext&) {
      return std::make_unique<LinearCoulomb>(p);
    });
  }
  {
    Spec s("mindlin", "Mindlin no-slip tangential stiffness 8 G* sqrt(R* overlap) with Coulomb limit; G* from the species");
    s.real("friction", Dimension::none(), "Coulomb sliding friction coefficient mu").in(Range::nonNegative());
    Factory<TangentialSlot>::add(catalog, "tangential_force", std::move(s), [](const Params& p, BuildContext&) {
      return std::make_unique<Mindlin>(p);
    });
  }
}

}  // namespace dpm
