#pragma once
// Velocity Verlet over the owned particles, as flat loops over raw arrays. The arrays are handed over as
// restrict-qualified pointers: through the vectors themselves, every store to a double could alias the
// vectors' own data pointers, and the compiler reloaded them in each iteration (measured: 40% of B1 was
// integration before this). The arithmetic is exactly that of the Eigen expressions it replaces.
#include <cstddef>

#include "core/vec.hpp"

namespace dpm {

class ParticleStore;

struct DriftResult {
  double finiteSum = 0;       // sum of every position, velocity and angular velocity: non-finite if one is
  double largestMoveSq = 0;   // largest squared displacement from the reference positions (0 without them)
};

// Over the free owned particles [0, mobile()): v += (dt/2) F/m, w += (dt/2) T/I, x += dt v; with `reference` (the positions the pair list was built
// from, or nullptr) also the largest displacement since then.
DriftResult halfKickAndDrift(ParticleStore& p, double dt, const Vec3* reference);

// v += h F/m, w += h T/I.
void kick(ParticleStore& p, double h);

// F = m g, T = 0 for the free owned particles, F = T = 0 for the held ones (ghosts never receive forces: every pair acts on an owned
// particle and its reaction goes to an owned one, or to none when the partner is owned by another rank).
void resetForces(ParticleStore& p, const Vec3& gravity);

}  // namespace dpm
