#pragma once
// Held particles: particles that are not integrated but fixed in place or moved by a prescribed motion
// (a rough base, a conveyor belt of particles, a rotating rough drum wall). A case names, in `motions`, which
// species are held and how; every particle of those species is held from the moment it is created. Their
// velocity enters the contacts (a belt drags by friction), they feel no force and no gravity, and the work
// they do on the free particles is booked in the energy balance like the work of moving walls.
#include <memory>
#include <string>
#include <vector>

#include "core/vec.hpp"

namespace dpm {

class BinaryReader;
class BinaryWriter;
class Catalog;
class ParticleStore;

class HeldMotion {
 public:
  virtual ~HeldMotion() = default;
  // Whether the particles move at all (a fixed motion leaves them and their zero velocities alone).
  virtual bool moves() const = 0;
  // One step from t to t + dt: begin() once, then move() for every particle of the motion, then end().
  // move() sets the particle's position at t + dt and its velocity and angular velocity at t + dt.
  virtual void begin(double /*t*/, double /*dt*/) {}
  virtual void move(ParticleStore& p, std::size_t i) const = 0;
  virtual void end() {}
  // The velocities at time t of a particle at its present position (before the first force computation).
  virtual void setVelocity(ParticleStore& p, std::size_t i, double t) const = 0;
  virtual std::string describe() const = 0;  // for the build summary
  // A controller's output in place of the prescribed speed, from the next step on (a conveyor's belt speed;
  // protocol/controller.cpp checks at build time that the motion is one that has a speed).
  virtual void setControlledSpeed(double) {}
  // Checkpoints: what the motion itself remembers (a rigid body's reference point and orientation).
  virtual void saveState(BinaryWriter&) const {}
  virtual void restoreState(BinaryReader&) {}
};

void registerHeldMotions(Catalog& catalog);

}  // namespace dpm
