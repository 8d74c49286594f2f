#pragma once
// The contact law between two species, resolved from the case's slots into the numbers the force
// kernel needs. One PairLaw per species pair; the kernel reads it without any per-contact dispatch.
#include <cmath>
#include <numbers>

namespace dpm {

struct PairLaw {
  double normalStiffness = 0;      // kn [N/m]
  double normalDamping = 0;        // gn [kg/s], force gn * (rate of overlap)
  double tangentialStiffness = 0;  // kt [N/m]
  double friction = 0;             // Coulomb coefficient mu
  bool hasTangential = false;

  // Duration of a binary collision of the linear spring-dashpot with this reduced mass; for an
  // overdamped contact (no rebound) the undamped half period, which still sets the integration scale.
  double contactDuration(double reducedMass) const {
    const double w0sq = normalStiffness / reducedMass;
    const double eta = normalDamping / (2 * reducedMass);
    const double wsq = w0sq - eta * eta;
    return std::numbers::pi / std::sqrt(wsq > 0 ? wsq : w0sq);
  }
};

}  // namespace dpm
