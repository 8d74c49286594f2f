#pragma once
// One contact as outputs see it (VTK contact network, HDF5 snapshots, coordination numbers): recorded by
// the force loop only in the steps whose forces an output will write.
#include <cstdint>

#include "core/vec.hpp"

namespace dpm {

struct ContactRecord {
  std::uint64_t first = 0;   // particle id
  std::uint64_t second = 0;  // particle id; unused for a wall contact
  int wall = -1;             // wall index (0-based), or -1 between two particles
  Vec3 point;                // contact point (midway into the overlap)
  Vec3 normal;               // unit, from `first` towards `second` (or the wall)
  double overlap = 0;        // m, negative within an adhesion range; beyond the start's offset (below)
  // m: the part of the overlap that simulation.initial_overlap's offset takes out of the force law, 0 without it.
  // The centres are r1 + r2 - overlap - startOffset apart (what a stress measurement's branch vector needs).
  double startOffset = 0;
  Vec3 normalForce;          // on `first`, N (the component along the normal)
  Vec3 tangentialForce;      // on `first`, N (the rest)
};

}  // namespace dpm
