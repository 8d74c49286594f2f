#pragma once
#include "walls/wall.hpp"

namespace dpm {

// An infinite plane through its reference point. Particles live on the side the normal points to.
class PlaneWall final : public Wall {
 public:
  PlaneWall(int species, const Vec3& point, const Vec3& normal, WallMotion motion = {});

  SurfaceMesh surface(const Box& view) const override;
  Vec3 point() const { return reference(); }
  Vec3 normal() const { return directionToWorld(normal_); }

 protected:
  void localContacts(const Vec3& x, double range, std::vector<WallContact>& out) const override;

 private:
  Vec3 normal_;  // body frame
};

}  // namespace dpm
