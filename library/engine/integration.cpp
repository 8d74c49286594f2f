#include "engine/integration.hpp"

#include <algorithm>

#include "particles/particle_store.hpp"

namespace dpm {

namespace {
// One loop for the kicks and the drift: v += h F/m, w += h T/I, then (kDrift) x += dt v with the finite
// watch, and (kWatchMoves) the largest move from the reference positions x0. The variants are compiled
// apart, so each pays only for what it does (and no second restrict pointer into the positions stands in
// for absent reference positions, which would break the promise restrict makes).
template <bool kDrift, bool kWatchMoves>
DriftResult integrate(ParticleStore& p, double h, double dt, const double* __restrict x0) {
  const std::size_t n = p.mobile();  // the held particles are moved by their motion, if at all
  double* __restrict x = flatData(p.position);
  double* __restrict v = flatData(p.velocity);
  double* __restrict w = flatData(p.angularVelocity);
  const double* __restrict f = flatData(p.force);
  const double* __restrict t = flatData(p.torque);
  const double* __restrict invMass = p.invMass.data();
  const double* __restrict invInertia = p.invInertia.data();
  double sum = 0, largest = 0;
  for (std::size_t i = 0; i < 3 * n; i += 3) {
    const double a = h * invMass[i / 3], b = h * invInertia[i / 3];
    const double v0 = v[i] + a * f[i], v1 = v[i + 1] + a * f[i + 1], v2 = v[i + 2] + a * f[i + 2];
    const double w0 = w[i] + b * t[i], w1 = w[i + 1] + b * t[i + 1], w2 = w[i + 2] + b * t[i + 2];
    v[i] = v0, v[i + 1] = v1, v[i + 2] = v2;
    w[i] = w0, w[i + 1] = w1, w[i + 2] = w2;
    if constexpr (kDrift) {
      const double y0 = x[i] + dt * v0, y1 = x[i + 1] + dt * v1, y2 = x[i + 2] + dt * v2;
      x[i] = y0, x[i + 1] = y1, x[i + 2] = y2;
      sum += (y0 + y1 + y2) + (v0 + v1 + v2) + (w0 + w1 + w2);
      if constexpr (kWatchMoves) {
        const double d0 = y0 - x0[i], d1 = y1 - x0[i + 1], d2 = y2 - x0[i + 2];
        largest = std::max(largest, d0 * d0 + d1 * d1 + d2 * d2);
      }
    }
  }
  return {sum, largest};
}
}  // namespace

DriftResult halfKickAndDrift(ParticleStore& p, double dt, const Vec3* reference) {
  if (reference) return integrate<true, true>(p, 0.5 * dt, dt, reinterpret_cast<const double*>(reference));
  return integrate<true, false>(p, 0.5 * dt, dt, nullptr);
}

void kick(ParticleStore& p, double h) { integrate<false, false>(p, h, 0, nullptr); }

void resetForces(ParticleStore& p, const Vec3& gravity) {
  const std::size_t n = p.mobile(), owned = p.owned();
  double* __restrict f = flatData(p.force);
  double* __restrict t = flatData(p.torque);
  const double* __restrict invMass = p.invMass.data();
  std::fill(t, t + 3 * owned, 0.0);
  if (gravity.isZero(0)) {
    std::fill(f, f + 3 * owned, 0.0);
    return;
  }
  std::fill(f + 3 * n, f + 3 * owned, 0.0);  // held particles: what their contacts take, no weight
  for (std::size_t i = 0; i < n; ++i)
    for (int c = 0; c < 3; ++c) f[3 * i + c] = gravity[c] / invMass[i];
}

}  // namespace dpm
