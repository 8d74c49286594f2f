// Normal slot 'linear_spring_dashpot': F = kn * overlap + gn * (rate of overlap), along the normal.
#include "contact/slots.hpp"
#include "registry/factory.hpp"

namespace dpm {
namespace {

struct LinearSpringDashpot final : NormalSlot {
  double stiffness, damping;
  explicit LinearSpringDashpot(const Params& p) : stiffness(p.real("stiffness")), damping(p.real("damping")) {}
  void configure(PairLaw& law) const override {
    law.normalStiffness = stiffness;
    law.normalDamping = damping;
  }
};

}  // namespace

void registerNormalSlots(Catalog& catalog) {
  catalog.kind("normal_force", "normal contact force between two surfaces (a contact-law slot)");
  Spec s("linear_spring_dashpot", "linear spring and dashpot along the normal: F = kn*overlap + gn*d(overlap)/dt");
  s.real("stiffness", Dimension::Stiffness(), "normal spring stiffness kn").in(Range::positive());
  s.real("damping", Dimension::Damping(), "normal dashpot coefficient gn").byDefault("0").in(Range::nonNegative());
  Factory<NormalSlot>::add(catalog, "normal_force", std::move(s), [](const Params& p, BuildContext&) {
    return std::make_unique<LinearSpringDashpot>(p);
  });
}

}  // namespace dpm
