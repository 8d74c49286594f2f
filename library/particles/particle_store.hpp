#pragma once
// The particle store: struct of arrays. Owned particles come first, ghosts (periodic images now,
// copies from neighbouring ranks once the MPI engine lands) after them. Every particle has a stable
// global id, so that contact history and output never depend on the storage order.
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
  std::vector<std::uint64_t> id;
  // For a ghost: the index of the owned particle it images on this rank, or -1 if it is owned elsewhere.
  std::vector<int> origin;

  std::size_t owned() const { return owned_; }
  std::size_t size() const { return id.size(); }
  bool isGhost(std::size_t i) const { return i >= owned_; }

  // Adds an owned particle with the next free id. Drops the ghosts (the engine makes them again).
  std::size_t addOwned(const Vec3& x, const Vec3& v, double r, double density, int speciesIndex);
  void clearGhosts();
  void reserve(std::size_t n);  // room for n particles, owned and ghosts, in every array
  // Removes owned particle i and drops the ghosts; the last owned particle takes its place.
  void removeOwned(std::size_t i);
  std::size_t addImage(std::size_t of, const Vec3& shift);
  // Reorders the owned particles: the k-th becomes the one that was at order[k]. Drops the ghosts.
  void permuteOwned(const std::vector<std::uint32_t>& order);  // a ghost copy of particle `of`, moved by `shift`

  double mass(std::size_t i) const { return 1.0 / invMass[i]; }
  std::uint64_t nextId() const { return nextId_; }

  // Checkpoints: the owned particles, bit for bit, and the next id. restoreState checks what it reads
  // (equal lengths, known species, finite positive radii and masses, unique ids below the next id).
  void saveState(BinaryWriter& out) const;
  void restoreState(BinaryReader& in, int speciesCount);

 private:
  void resize(std::size_t n);
  // Every per-particle array, for operations that treat them alike (resize, reorder, ...).
  template <class F>
  void forEachArray(F&& f) {
    f(position), f(velocity), f(angularVelocity), f(force), f(torque);
    f(radius), f(invMass), f(invInertia);
    f(species), f(id), f(origin);
  }
  std::size_t owned_ = 0;
  std::uint64_t nextId_ = 0;
};

}  // namespace dpm
