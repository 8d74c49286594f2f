// Slots for rolling resistance, torsion resistance and reversible adhesion.
#include "contact/slots.hpp"
#include "registry/factory.hpp"

namespace dpm {
namespace {

// Each of these slots only copies numbers into the PairLaw: one small class template serves them all.
template <class Base, class Apply>
struct CopySlot final : Base {
  Apply apply;
  explicit CopySlot(Apply a) : apply(std::move(a)) {}
  void configure(PairLaw& law, const Species&, const Species&) const override { apply(law); }
};

template <class Base, class Apply>
std::unique_ptr<Base> copySlot(Apply apply) {
  return std::make_unique<CopySlot<Base, Apply>>(std::move(apply));
}

const Dimension kTorque = Dimension::Force() * Dimension::Length();
const Dimension kTorsionStiffness = kTorque * Dimension::Angle().pow(-1);
const Dimension kTorsionDamping = kTorsionStiffness * Dimension::Time();

}  // namespace

void registerResistanceSlots(Catalog& catalog) {
  catalog.kind("rolling_resistance", "resistance to rolling at a contact (a contact-law slot)");
  {
    Spec s("spring_dashpot_slider",
           "spring and dashpot on the rolling displacement R* (w_i - w_j) x n, limited by mu_r |Fn|; holds a "
           "sphere still on a slope up to tan(angle) = mu_r");
    s.real("stiffness", Dimension::Stiffness(), "rolling spring stiffness kr").in(Range::positive());
    s.real("damping", Dimension::Damping(), "rolling dashpot coefficient").byDefault("0").in(Range::nonNegative());
    s.real("friction", Dimension::none(), "rolling friction coefficient mu_r").in(Range::nonNegative());
    Factory<RollingSlot>::add(catalog, "rolling_resistance", std::move(s), [](const Params& p, BuildContext&) {
      return copySlot<RollingSlot>([k = p.real("stiffness"), g = p.real("damping"), mu = p.real("friction")](PairLaw& law) {
        law.rolling = RollingModel::SpringDashpotSlider;
        law.rollingStiffness = k;
        law.rollingDamping = g;
        law.rollingFriction = mu;
      });
    });
  }
  {
    Spec s("constant_torque",
           "a torque mu_r R* |Fn| against the relative rolling, ramped linearly to zero below a regularisation speed");
    s.real("friction", Dimension::none(), "rolling friction coefficient mu_r").in(Range::nonNegative());
    s.real("regularisation_speed", Dimension::Velocity(),
           "rolling speed R* |w_i - w_j| below which the torque falls linearly to zero (avoids chatter at rest)")
        .byDefault("1e-4")
        .in(Range::positive());
    Factory<RollingSlot>::add(catalog, "rolling_resistance", std::move(s), [](const Params& p, BuildContext&) {
      return copySlot<RollingSlot>([mu = p.real("friction"), v = p.real("regularisation_speed")](PairLaw& law) {
        law.rolling = RollingModel::ConstantTorque;
        law.rollingFriction = mu;
        law.rollingRegularisation = v;
      });
    });
  }

  catalog.kind("torsion_resistance", "resistance to relative spin about the contact normal (a contact-law slot)");
  {
    Spec s("spring_dashpot_slider", "torsion spring and dashpot on the relative twist, limited by mu_o R* |Fn|");
    s.real("stiffness", kTorsionStiffness, "torsion spring stiffness").in(Range::positive());
    s.real("damping", kTorsionDamping, "torsion dashpot coefficient").byDefault("0").in(Range::nonNegative());
    s.real("friction", Dimension::none(), "torsion friction coefficient mu_o").in(Range::nonNegative());
    Factory<TorsionSlot>::add(catalog, "torsion_resistance", std::move(s), [](const Params& p, BuildContext&) {
      return copySlot<TorsionSlot>([k = p.real("stiffness"), g = p.real("damping"), mu = p.real("friction")](PairLaw& law) {
        law.torsion = TorsionModel::SpringDashpotSlider;
        law.torsionStiffness = k;
        law.torsionDamping = g;
        law.torsionFriction = mu;
      });
    });
  }

  catalog.kind("adhesion", "attraction between surfaces (a contact-law slot)");
  {
    Spec s("linear_reversible",
           "attraction max_force in contact, falling linearly to zero at a separation max_force/stiffness; "
           "the same on approach and separation");
    s.real("stiffness", Dimension::Stiffness(), "slope k_a of the attraction outside contact").in(Range::positive());
    s.real("max_force", Dimension::Force(), "attraction f_max at contact").in(Range::positive());
    Factory<AdhesionSlot>::add(catalog, "adhesion", std::move(s), [](const Params& p, BuildContext&) {
      return copySlot<AdhesionSlot>([k = p.real("stiffness"), f = p.real("max_force")](PairLaw& law) {
        law.adhesion = AdhesionModel::LinearReversible;
        law.adhesionStiffness = k;
        law.adhesionForce = f;
      });
    });
  }
}

}  // namespace dpm
