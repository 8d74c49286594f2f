#pragma once
#include <cmath>

#include "walls/wall.hpp"

namespace dpm {

// An infinite plane through its reference point. Particles live on the side the normal points to.
class PlaneWall final : public Wall {
 public:
  PlaneWall(int species, const Vec3& point, const Vec3& normal, WallMotion motion = {});

  SurfaceMesh surface(const Box& view) const override;
  bool invariantAlong(const Vec3& direction) const override { return std::abs(normal().dot(direction)) < 1e-9; }
  bool unbounded() const override { return true; }
  Vec3 point() const { return reference(); }
  Vec3 normal() const { return directionToWorld(normal_); }

 protected:
  void localContacts(const Vec3& x, double range, std::vector<WallContact>& out) const override;

 private:
  Vec3 normal_;  // body frame
};

}  // namespace dpm
