#pragma once
#include "core/vec.hpp"

namespace dpm {

// An axis-aligned box.
struct Box {
  Vec3 min = Vec3::Zero(), max = Vec3::Zero();
  Vec3 size() const { return max - min; }
  Vec3 centre() const { return 0.5 * (min + max); }
  bool contains(const Vec3& x) const { return (x.array() >= min.array()).all() && (x.array() <= max.array()).all(); }
  bool contains(const Box& b) const { return contains(b.min) && contains(b.max); }
  bool hasVolume() const { return (max.array() > min.array()).all(); }
};

}  // namespace dpm
