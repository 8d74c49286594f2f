#pragma once
// A wall: a surface that particles collide with, made of a species. Every wall can move: its body frame
// translates with a velocity and rotates with an angular velocity about its reference point, both
// muParser expressions of t. Walls report the force and torque that particles exert on them.
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "core/box.hpp"
#include "core/vec.hpp"
#include "expr/time_function.hpp"

namespace dpm {

class BinaryReader;
class BinaryWriter;
class Catalog;
class Params;
class Spec;

// A polygonal picture of a wall for output (VTK), clipped to a view box for unbounded walls.
struct SurfaceMesh {
  std::vector<Vec3> points;
  std::vector<std::vector<int>> polygons;
};

// One contact between a sphere centre and a wall surface.
struct WallContact {
  double distance;     // from the surface to the centre
  Vec3 normal;         // unit, from the wall towards the centre
  std::uint32_t feature = 0;  // which part of the wall (a triangle of a mesh), so history follows it
};

struct WallMotion {
  TimeVector velocity;         // of the reference point
  TimeVector angularVelocity;  // about the reference point
  // 'motion_starts: by_event': the wall rests until an event's start_wall_motion, then moves with the
  // expressions evaluated at the time since that start (t - t_start), so a ramp "2*pi*min(t, 1)" ramps from then.
  bool startsByEvent = false;
  static WallMotion fromParams(const Params& p);  // the keys that declareMotion() adds
};

// The solid a wall encloses, for the region 'inside_wall' (regions/inside_wall_region.cpp), in the world frame
// at the wall's pose when it was asked (the region does not follow a moving wall).
struct WallSolid {
  // Negative inside, positive outside, never larger in magnitude than the distance to the surface.
  std::function<double(const Vec3&)> signedDistance;
  Box bounds;  // a box around the solid; infinite in the directions it is unbounded in
  // Its exact volume within a box (the domain), where the kind knows it; nullopt otherwise.
  std::function<std::optional<double>(const Box&)> volumeWithin;
};

class Wall {
 public:
  Wall(int species, const Vec3& reference, WallMotion motion);
  virtual ~Wall() = default;

  int species() const { return species_; }

  // Appends the contacts of a sphere centre x with this wall closer than `range` (world frame).
  void contacts(const Vec3& x, double range, std::vector<WallContact>& out) const;
  // Velocity of the wall's material point at x.
  Vec3 velocityAt(const Vec3& x) const { return velocity_ + angularVelocity_.cross(x - reference_); }
  const Vec3& angularVelocity() const { return angularVelocity_; }
  const Vec3& velocity() const { return velocity_; }  // of the reference point
  const Eigen::Matrix3d& rotation() const { return rotation_; }  // body frame to world frame
  // Moves the wall from time t to t + dt (midpoint rule for both translation and rotation).
  void advance(double t, double dt);
  // A controller's part of the velocity (protocol/controller.hpp), added to the prescribed one from time t on.
  // Not in the wall's checkpoint state: the controller keeps it and sets it again on restart.
  void setControlledVelocity(const Vec3& v, double t);
  // The velocities at time t from the motion's expressions (after an event changed a parameter they read).
  void refreshVelocity(double t);
  // A wall whose motion starts by an event: when it started (t_start, -1 before); startMotion(t) starts it at t.
  bool startsByEvent() const { return motion_.startsByEvent; }
  double motionStart() const { return motionStart_; }
  void startMotion(double t);
  void restoreMotionStart(double t) { motionStart_ = t; }  // from a checkpoint (protocol section): -1 or a time
  // The solid inside the wall, if its kind has one (cylinder, intersection); nullopt otherwise.
  virtual std::optional<WallSolid> solid() const { return std::nullopt; }
  virtual SurfaceMesh surface(const Box& view) const = 0;

  // For the periodic-axis rule (engine/scene_rules.hpp): a wall may meet a periodic axis only if a shift
  // along it leaves the wall unchanged (a plane parallel to it, a cylinder about it) or if the wall is
  // bounded and lies within the domain along it. `direction` is a unit vector in the world frame.
  virtual bool invariantAlong(const Vec3& /*direction*/) const { return false; }
  virtual bool unbounded() const { return false; }

  const Vec3& reference() const { return reference_; }
  Vec3 toWorld(const Vec3& local) const { return reference_ + rotation_ * local; }
  Vec3 directionToWorld(const Vec3& local) const { return rotation_ * local; }

  // Checkpoints: position, orientation, velocities and the last force and torque, bit for bit (the
  // motion itself is an expression of t from the case).
  void saveState(BinaryWriter& out) const;
  void restoreState(BinaryReader& in);

  // Force and torque (about the reference point) exerted on the wall by particles in the last step.
  Vec3 force = Vec3::Zero(), torque = Vec3::Zero();

 protected:
  // The same in the wall's body frame, where x is relative to the reference point.
  virtual void localContacts(const Vec3& x, double range, std::vector<WallContact>& out) const = 0;

 private:
  int species_;
  Vec3 reference_;
  Eigen::Matrix3d rotation_ = Eigen::Matrix3d::Identity();
  WallMotion motion_;
  Vec3 velocity_, angularVelocity_;
  Vec3 controlled_ = Vec3::Zero();
  double motionStart_ = -1;  // t_start of a motion that starts by an event; -1 until then
  Vec3 motionVelocity(double t) const;
  Vec3 motionAngularVelocity(double t) const;
};

// Adds the motion keys (velocity, angular_velocity) to a wall's spec.
void declareMotion(Spec& spec);

void registerWalls(Catalog& catalog);

}  // namespace dpm
