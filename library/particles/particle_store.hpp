#pragma once
// The particle store: struct of arrays. Owned particles come first, ghosts (periodic images now,
// copies from neighbouring ranks once the MPI engine lands) after them. Every particle has a stable
// global id, so that contact history and output never depend on the storage order.
//
// Owned particles are either free (integrated) or held: fixed, or moved by a prescribed motion
// (engine/held_motion.hpp). The free ones come first, [0, mobile()), so that the integration runs over a
// plain range and a scene without held particles pays nothing for them; held particles have zero inverse
// mass and inertia (they are not pushed), which also makes every contact with them see the free particle's
// own mass, as a wall contact does.
#include <cstdint>
#include <vector>

#include "core/vec.hpp"

namespace dpm {
class BinaryReader;
class BinaryWriter;
}

namespace dpm {

class ParticleStore {
 public:
  std::vector<Vec3> position, velocity, angularVelocity, force, torque;
  std::vector<double> radius, invMass, invInertia;
  std::vector<int> species;
  // The motion that holds the particle (an index into the scene's held motions), or kFree.
  std::vector<std::int16_t> motion;
  static constexpr std::int16_t kFree = -1;
  std::vector<std::uint64_t> id;
  // For a ghost: the index of the owned particle it images on this rank, or -1 if it is owned elsewhere.
  std::vector<int> origin;

  std::size_t owned() const { return owned_; }
  std::size_t mobile() const { return mobile_; }  // the free owned particles: [0, mobile())
  bool isHeld(std::size_t i) const { return motion[i] != kFree; }
  std::size_t size() const { return id.size(); }
  bool isGhost(std::size_t i) const { return i >= owned_; }

  // Adds an owned particle with the next free id. Drops the ghosts (the engine makes them again).
  std::size_t addOwned(const Vec3& x, const Vec3& v, double r, double density, int speciesIndex);
  void clearGhosts();
  void reserve(std::size_t n);  // room for n particles, owned and ghosts, in every array
  // Removes owned particle i and drops the ghosts; the last free (or held) particle takes its place, so the
  // free ones stay first.
  void removeOwned(std::size_t i);
  // Holds the owned particles whose species has a motion (motionOfSpecies[species], or kFree) and puts the
  // free ones first again, keeping the order within each part. Drops the ghosts.
  void holdBySpecies(const std::vector<std::int16_t>& motionOfSpecies);
  std::size_t addImage(std::size_t of, const Vec3& shift);  // a ghost copy of particle `of`, moved by `shift`
  // Reorders the owned particles: the k-th becomes the one that was at order[k]. Drops the ghosts. The order
  // must keep the free particles first.
  void permuteOwned(const std::vector<std::uint32_t>& order);

  double mass(std::size_t i) const { return 1.0 / invMass[i]; }
  std::uint64_t nextId() const { return nextId_; }

  // Checkpoints: the owned particles, bit for bit, and the next id. restoreState checks what it reads
  // (equal lengths, known species and motions, finite positive radii and masses, unique ids below the next id).
  void saveState(BinaryWriter& out) const;
  void restoreState(BinaryReader& in, int speciesCount, int motionCount);

 private:
  void resize(std::size_t n);
  std::size_t countMobile() const;
  // Every per-particle array, for operations that treat them alike (resize, reorder, ...).
  template <class F>
  void forEachArray(F&& f) {
    f(position), f(velocity), f(angularVelocity), f(force), f(torque);
    f(radius), f(invMass), f(invInertia);
    f(species), f(motion), f(id), f(origin);
  }
  std::size_t owned_ = 0;
  std::size_t mobile_ = 0;
  std::uint64_t nextId_ = 0;
};

}  // namespace dpm
