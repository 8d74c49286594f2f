#include "particles/particle_store.hpp"

#include <numbers>
#include <stdexcept>

namespace dpm {

void ParticleStore::resize(std::size_t n) {
  position.resize(n);
  velocity.resize(n);
  angularVelocity.resize(n);
  force.resize(n);
  torque.resize(n);
  radius.resize(n);
  invMass.resize(n);
  invInertia.resize(n);
  species.resize(n);
  id.resize(n);
  origin.resize(n);
}

std::size_t ParticleStore::addOwned(const Vec3& x, const Vec3& v, double r, double density, int speciesIndex) {
  if (size() != owned_) throw std::logic_error("addOwned called while ghosts are present");
  const std::size_t i = owned_;
  resize(i + 1);
  const double mass = density * 4.0 / 3.0 * std::numbers::pi * r * r * r;
  position[i] = x;
  velocity[i] = v;
  angularVelocity[i].setZero();
  force[i].setZero();
  torque[i].setZero();
  radius[i] = r;
  invMass[i] = 1.0 / mass;
  invInertia[i] = 1.0 / (0.4 * mass * r * r);  // solid sphere
  species[i] = speciesIndex;
  id[i] = nextId_++;
  origin[i] = -1;
  owned_ = i + 1;
  return i;
}

void ParticleStore::clearGhosts() { resize(owned_); }

void ParticleStore::removeOwned(std::size_t i) {
  if (size() != owned_) throw std::logic_error("removeOwned called while ghosts are present");
  const std::size_t last = owned_ - 1;
  if (i != last) {
    position[i] = position[last];
    velocity[i] = velocity[last];
    angularVelocity[i] = angularVelocity[last];
    force[i] = force[last];
    torque[i] = torque[last];
    radius[i] = radius[last];
    invMass[i] = invMass[last];
    invInertia[i] = invInertia[last];
    species[i] = species[last];
    id[i] = id[last];
    origin[i] = origin[last];
  }
  owned_ = last;
  resize(owned_);
}

std::size_t ParticleStore::addImage(std::size_t of, const Vec3& shift) {
  const std::size_t g = size();
  resize(g + 1);
  position[g] = position[of] + shift;
  velocity[g] = velocity[of];
  angularVelocity[g] = angularVelocity[of];
  force[g].setZero();
  torque[g].setZero();
  radius[g] = radius[of];
  invMass[g] = invMass[of];
  invInertia[g] = invInertia[of];
  species[g] = species[of];
  id[g] = id[of];
  origin[g] = of < owned_ ? static_cast<int>(of) : origin[of];
  return g;
}

}  // namespace dpm
