// Normal slots: 'linear_spring_dashpot' (given as stiffness and damping, or as restitution and contact
// duration) and 'hertz' (elastic Hertz with Tsuji's damping, which makes restitution speed-independent).
#include <cmath>
#include <limits>
#include <numbers>

#include "contact/slots.hpp"
#include "core/diagnostics.hpp"
#include "registry/factory.hpp"

namespace dpm {
namespace {

// clamp_tensile: the normal force never pulls (a floor of 0 instead of none).
double normalForceFloor(const Params& p) {
  return p.boolean("clamp_tensile") ? 0.0 : -std::numeric_limits<double>::infinity();
}

struct LinearSpringDashpot final : NormalSlot {
  PairLaw law;
  explicit LinearSpringDashpot(const Params& p) {
    law.normalForceFloor = normalForceFloor(p);
    const bool direct = p.has("stiffness"), physical = p.has("restitution") || p.has("contact_duration");
    if (direct == physical)
      throw CaseError(p.where, "give either 'stiffness' (and 'damping') or 'restitution' and 'contact_duration'");
    if (direct) {
      law.normalStiffness = p.real("stiffness");
      law.normalDamping = p.has("damping") ? p.real("damping") : 0;
      return;
    }
    if (!p.has("restitution") || !p.has("contact_duration") || p.has("damping"))
      throw CaseError(p.where, "with 'restitution' give 'contact_duration' too (and no 'damping')");
    // Inverse of t_c = pi / sqrt(w0^2 - eta^2), e = exp(-eta t_c), per unit reduced mass, so that e and t_c
    // hold for every pair of masses.
    const double e = p.real("restitution"), tc = p.real("contact_duration");
    if (e <= 0) throw CaseError(p.whereOf("restitution"), "'restitution' must be above 0 for the linear law");
    const double eta = -std::log(e) / tc;
    law.perReducedMass = true;
    law.normalStiffness = std::numbers::pi * std::numbers::pi / (tc * tc) + eta * eta;
    law.normalDamping = 2 * eta;
  }
  void configure(PairLaw& out, const Species&, const Species&) const override {
    out.normal = NormalModel::LinearSpringDashpot;
    out.normalStiffness = law.normalStiffness;
    out.normalDamping = law.normalDamping;
    out.perReducedMass = law.perReducedMass;
    out.normalForceFloor = law.normalForceFloor;
  }
};

// Tsuji et al. (1992): damping coefficient alpha(e) of eta_n = alpha sqrt(m* kn), kn = 2 E* sqrt(R* d).
double tsujiAlpha(double e) {
  if (e >= 1) return 0;  // elastic: the fit leaves a residual 3e-4 at e = 1
  const double c[] = {1.2728, -4.2783, 11.087, -22.348, 27.467, -18.022, 4.8218};
  double a = 0, power = 1;
  for (double coefficient : c) {
    a += coefficient * power;
    power *= e;
  }
  return std::max(0.0, a);
}

struct Hertz final : NormalSlot {
  double restitution, designSpeed, floor;
  SourceLocation where;
  explicit Hertz(const Params& p)
      : restitution(p.real("restitution")), designSpeed(p.real("design_speed")), floor(normalForceFloor(p)),
        where(p.where) {}
  void configure(PairLaw& out, const Species& a, const Species& b) const override {
    out.normal = NormalModel::Hertz;
    out.effectiveModulus = effectiveModulus(a, b, where, "Hertz");
    out.tsujiAlpha = tsujiAlpha(restitution);
    out.designSpeed = designSpeed;
    out.normalForceFloor = floor;
  }
};

}  // namespace

// Both normal laws: a dashpot pulls the surfaces together at the end of a contact (the overlap still positive,
// closing fast enough that g d' < -k d), which shows as a negative wall load; clamping stops it.
void declareClampTensile(Spec& s) {
  s.boolean("clamp_tensile",
            "never let the normal force pull: it is max(0, elastic + dissipative), so a contact ends when the force "
            "reaches zero (Schwager & Poeschel 2007, 'delayed recovery'); raises the restitution of a damped contact")
      .byDefault("false");
}

void registerNormalSlots(Catalog& catalog) {
  catalog.kind("normal_force", "normal contact force between two surfaces (a contact-law slot)");
  {
    Spec s("linear_spring_dashpot",
           "linear spring and dashpot along the normal, F = kn*overlap + gn*d(overlap)/dt; give kn (and gn), or "
           "the restitution and contact duration, which then hold for every pair of masses");
    s.real("stiffness", Dimension::Stiffness(), "normal spring stiffness kn").optional().in(Range::positive());
    s.real("damping", Dimension::Damping(), "normal dashpot coefficient gn (with 'stiffness'; default 0)")
        .optional()
        .in(Range::nonNegative());
    s.real("restitution", Dimension::none(), "coefficient of normal restitution e (with 'contact_duration')")
        .optional()
        .in(Range::closed(0, 1));
    s.real("contact_duration", Dimension::Time(), "duration t_c of a binary collision (with 'restitution')")
        .optional()
        .in(Range::positive());
    declareClampTensile(s);
    Factory<NormalSlot>::add(catalog, "normal_force", std::move(s), [](const Params& p, BuildContext&) {
      return std::make_unique<LinearSpringDashpot>(p);
    });
  }
  {
    Spec s("hertz",
           "Hertz elastic force (4/3) E* sqrt(R*) overlap^1.5 with Tsuji's damping, whose restitution does not depend "
           "on the impact speed; E* from the species' youngs_modulus and poisson_ratio");
    s.real("restitution", Dimension::none(), "coefficient of normal restitution e").byDefault("1").in(Range::closed(0, 1));
    s.real("design_speed", Dimension::Velocity(),
           "largest impact speed expected; sets the contact duration behind the default time step")
        .byDefault("1")
        .in(Range::positive());
    declareClampTensile(s);
    Factory<NormalSlot>::add(catalog, "normal_force", std::move(s), [](const Params& p, BuildContext&) {
      return std::make_unique<Hertz>(p);
    });
  }
}

}  // namespace dpm
