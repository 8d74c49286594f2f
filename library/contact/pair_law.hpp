#pragma once
// The contact law between two species, resolved from the case's slots into the numbers the force
// kernel needs. One PairLaw per species pair; each slot kind is an enum the kernel switches on, so an
// unused slot costs one predictable branch and no virtual call.
#include <cmath>
#include <limits>
#include <numbers>

namespace dpm {

enum class NormalModel { LinearSpringDashpot, Hertz };
enum class TangentialModel { None, LinearCoulomb, Mindlin };
enum class RollingModel { None, SpringDashpotSlider, ConstantTorque };
enum class TorsionModel { None, SpringDashpotSlider };
enum class AdhesionModel { None, LinearReversible };

struct PairLaw {
  // Normal. Linear: F = kn d + gn d', with kn, gn either given or scaled by the reduced mass of each
  // contact (when given as restitution and contact duration, which then hold for every pair of masses).
  NormalModel normal = NormalModel::LinearSpringDashpot;
  double normalStiffness = 0;  // kn [N/m], or kn/m* [1/s^2] when perReducedMass
  double normalDamping = 0;    // gn [kg/s], or gn/m* [1/s] when perReducedMass
  bool perReducedMass = false;
  // Hertz: F = (4/3) E* sqrt(R*) d^(3/2) + Tsuji damping alpha(e) sqrt((4/3) m* kn(d)) d', kn(d) = 2 E* sqrt(R* d).
  double effectiveModulus = 0;  // E* [Pa]
  double tsujiAlpha = 0;        // alpha(e)
  double designSpeed = 1;       // impact speed that sets the default time step [m/s]
  // The least normal force (elastic + dissipative): -infinity lets the dashpot pull at the end of a contact, as
  // the plain law does; 0 (clamp_tensile) never attracts. A floor rather than a flag: one branch-free max.
  double normalForceFloor = -std::numeric_limits<double>::infinity();

  // Tangential: a spring (stiffness kt, or Mindlin's 8 G* sqrt(R* d)) limited by Coulomb friction mu.
  TangentialModel tangential = TangentialModel::None;
  double tangentialStiffness = 0;  // kt [N/m]
  double effectiveShearModulus = 0;  // G* [Pa] (Mindlin)
  double friction = 0;

  // Rolling resistance: a spring-dashpot on the rolling displacement, limited to mu_r |Fn| (torque mu_r R* |Fn|);
  // or a constant torque mu_r R* |Fn| against the rolling, ramped linearly below a regularisation speed.
  RollingModel rolling = RollingModel::None;
  double rollingStiffness = 0, rollingDamping = 0, rollingFriction = 0, rollingRegularisation = 0;

  // Torsion resistance: a spring-dashpot on the relative twist, limited to mu_o R* |Fn| (a torque).
  TorsionModel torsion = TorsionModel::None;
  double torsionStiffness = 0, torsionDamping = 0, torsionFriction = 0;

  // Reversible adhesion: an attraction f_max at contact that falls linearly to zero at a separation
  // f_max / k_a; the same on loading and unloading.
  AdhesionModel adhesion = AdhesionModel::None;
  double adhesionStiffness = 0, adhesionForce = 0;

  // Largest surface separation at which the pair interacts (0 without adhesion).
  double interactionDistance() const {
    return adhesion == AdhesionModel::LinearReversible ? adhesionForce / adhesionStiffness : 0;
  }

  // Duration of a binary collision with this reduced mass and radius: exact for the linear law (for an
  // overdamped contact the undamped half period, which still sets the scale); for Hertz, the elastic
  // duration at the design speed, 2.868 (m*^2 / (R* E*^2 v))^(1/5).
  double contactDuration(double reducedMass, double reducedRadius) const {
    if (normal == NormalModel::Hertz)
      return 2.868 * std::pow(reducedMass * reducedMass /
                                  (reducedRadius * effectiveModulus * effectiveModulus * designSpeed), 0.2);
    const double k = perReducedMass ? normalStiffness * reducedMass : normalStiffness;
    const double g = perReducedMass ? normalDamping * reducedMass : normalDamping;
    const double w0sq = k / reducedMass;
    const double eta = g / (2 * reducedMass);
    const double wsq = w0sq - eta * eta;
    return std::numbers::pi / std::sqrt(wsq > 0 ? wsq : w0sq);
  }
};

}  // namespace dpm
