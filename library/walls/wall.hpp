#pragma once
// A wall: a surface particles collide with, made of a species. Walls may move; they report the
// force and torque that particles exert on them.
#include <string>
#include <vector>

#include "core/box.hpp"
#include "core/vec.hpp"

namespace dpm {

class Catalog;

// A polygonal picture of a wall for output (VTK), clipped to a view box for unbounded walls.
struct SurfaceMesh {
  std::vector<Vec3> points;
  std::vector<std::vector<int>> polygons;
};

class Wall {
 public:
  explicit Wall(int species) : species_(species) {}
  virtual ~Wall() = default;

  int species() const { return species_; }

  // For a sphere centre x: its distance from the surface and the unit normal from the wall towards x.
  // Returns false when x is farther than `range` from the wall, so that no contact is possible.
  virtual bool distance(const Vec3& x, double range, double& d, Vec3& normal) const = 0;
  // Velocity of the wall's material point at x.
  virtual Vec3 velocityAt(const Vec3& x) const = 0;
  // Moves the wall from time t to t + dt.
  virtual void advance(double t, double dt) = 0;
  virtual SurfaceMesh surface(const Box& view) const = 0;

  // Force and torque (about the origin) exerted on the wall by particles in the last step.
  Vec3 force = Vec3::Zero(), torque = Vec3::Zero();

 private:
  int species_;
};

void registerWalls(Catalog& catalog);

}  // namespace dpm
