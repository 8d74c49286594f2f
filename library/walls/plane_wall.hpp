#pragma once
#include "expr/time_function.hpp"
#include "walls/wall.hpp"

namespace dpm {

// An infinite plane. Particles live on the side the normal points to.
class PlaneWall final : public Wall {
 public:
  PlaneWall(int species, const Vec3& point, const Vec3& normal, TimeVector velocity);

  bool distance(const Vec3& x, double range, double& d, Vec3& normal) const override;
  Vec3 velocityAt(const Vec3&) const override { return currentVelocity_; }
  void advance(double t, double dt) override;
  SurfaceMesh surface(const Box& view) const override;

  const Vec3& point() const { return point_; }
  const Vec3& normal() const { return normal_; }

 private:
  Vec3 point_, normal_;
  TimeVector velocity_;
  Vec3 currentVelocity_;
};

}  // namespace dpm
