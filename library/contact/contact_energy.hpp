#pragma once
// The energy audit of the contacts: what they store (elastic energy) and what they dissipate, by mechanism,
// computed from the contact law's own terms — not as the residual of the particles' energy — so that the
// balance kinetic + potential + stored + dissipated - wall work - inserted + removed - wrapped = at start
// is a test of the forces and the integration (docs/energy-balance.md). Only scenes that ask for it pay for it:
// the force kernel is compiled with `NoAudit` otherwise, which adds no instruction.
#include <algorithm>

namespace dpm {

// One spring of a contact (tangential, rolling, torsion) within one step: `carried` is the energy of the
// springs that go into the step, at this step's stiffness (a Mindlin spring stiffens with the overlap);
// `stored` what they hold after it; `lost` what the slider (the Coulomb cap shortening the spring) and the
// dashpot took. Energy that springs lose without work — a contact that ends, a Mindlin spring that softens
// as the overlap shrinks — is the difference between last step's `stored` and this step's `carried`.
struct SpringTally {
  double carried = 0, stored = 0, lost = 0;
};

// The sums over every contact of one force computation.
struct ContactEnergyTally {
  double normalStored = 0, normalLost = 0;  // the normal spring's elastic energy, the normal dashpot
  double adhesionStored = 0;                // the reversible adhesion's potential (negative: a well)
  SpringTally tangential, rolling, torsion;
};

// The kernel's audit parameter: NoAudit compiles the audit away; TallyContactEnergy adds each contact's terms,
// multiplied by `weight` (1; 1/2 for a contact whose other half is computed elsewhere).
struct NoAudit {
  static constexpr bool kOn = false;
};
struct TallyContactEnergy {
  static constexpr bool kOn = true;
  ContactEnergyTally* tally;
  double weight = 1;
};

// The audit's running totals over the run (saved in checkpoints).
struct ContactEnergyLedger {
  // stored at the last force computation
  double normal = 0, adhesion = 0, tangential = 0, rolling = 0, torsion = 0;
  double storedAtStart = 0;  // elastic + adhesion energy of the contacts at t = 0
  bool started = false;
  // dissipated since t = 0
  double dissipatedNormal = 0, dissipatedTangential = 0, dissipatedRolling = 0, dissipatedTorsion = 0;

  double stored() const { return normal + adhesion + tangential + rolling + torsion; }
  double dissipated() const {
    return dissipatedNormal + dissipatedTangential + dissipatedRolling + dissipatedTorsion;
  }
  // Books one force computation. The normal dashpot's `lost` is power x dt already; a spring's dissipation is
  // what the slider and dashpot took plus what it lost without work since the last step.
  void book(const ContactEnergyTally& t) {
    dissipatedNormal += t.normalLost;
    dissipatedTangential += t.tangential.lost + (tangential - t.tangential.carried);
    dissipatedRolling += t.rolling.lost + (rolling - t.rolling.carried);
    dissipatedTorsion += t.torsion.lost + (torsion - t.torsion.carried);
    normal = t.normalStored, adhesion = t.adhesionStored;
    tangential = t.tangential.stored, rolling = t.rolling.stored, torsion = t.torsion.stored;
    if (!started) storedAtStart = stored(), started = true;
  }
};

// The potential of the reversible linear adhesion (contact_kernel.hpp): an attraction f that falls linearly
// to zero at a separation f / k, constant f in contact. Zero beyond the range, -f^2 / 2k at contact.
inline double adhesionPotential(double force, double stiffness, double overlap) {
  if (overlap > 0) return -0.5 * force * force / stiffness - force * overlap;
  const double f = std::max(0.0, force + stiffness * overlap);
  return -0.5 * f * f / stiffness;
}

}  // namespace dpm
