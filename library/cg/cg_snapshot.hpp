#pragma once
// One moment of a granular system as coarse-graining sees it, whether it comes from the running simulation or
// from a snapshot of an earlier run's HDF5 file: the two paths fill the same arrays in the same order, so the
// fields they give are the same bit for bit.
#include <cstdint>
#include <vector>

#include "core/vec.hpp"

namespace dpm {

class Simulation;

struct CgContact {
  // Indices into the snapshot's particles of the two bodies, -1 for a wall or a particle the snapshot lacks.
  long first = -1, second = -1;
  Vec3 point;           // contact point
  Vec3 firstCentre;     // centre of `first`
  Vec3 secondCentre;    // centre of `second` as the contact sees it (its periodic image), unused for a wall
  Vec3 force;           // on `first` (normal + tangential); `second` gets the opposite
  Vec3 normal;          // unit, from first towards second (or the wall)
};

struct CgSnapshot {
  double time = 0;
  long step = 0;
  std::vector<std::int32_t> species;
  std::vector<double> radius, mass;
  std::vector<Vec3> position, velocity;
  std::vector<char> held;  // held particles (fixed, prescribed motion) are boundary, not material
  bool hasContacts = false;
  std::vector<CgContact> contacts;

  std::size_t size() const { return radius.size(); }
  // Fills the contacts from the contact records' own fields (ids, point, normal, overlap, start offset, forces).
  // `ids` are the particles' ids in the order of this snapshot's arrays.
  struct Record {
    std::uint64_t first = 0, second = 0;
    int wall = -1;
    Vec3 point, normal, normalForce, tangentialForce;
    double overlap = 0, startOffset = 0;
  };
  void setContacts(const std::vector<std::uint64_t>& ids, const std::vector<Record>& records);
};

// The owned particles and the recorded contacts of the simulation's last force computation.
CgSnapshot snapshotOf(const Simulation& simulation, bool withContacts);

}  // namespace dpm
