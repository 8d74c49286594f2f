#include "walls/wall.hpp"

#include "io/binary_stream.hpp"
#include "params/params.hpp"
#include "params/spec.hpp"

namespace dpm {

Wall::Wall(int species, const Vec3& reference, WallMotion motion)
    : species_(species), reference_(reference), motion_(std::move(motion)) {
  refreshVelocity(0);  // once every member is set (the start time too)
}

// Before an event starts it, a motion that starts by an event is at rest; after, its clock starts at t_start.
Vec3 Wall::motionVelocity(double t) const {
  if (!motion_.startsByEvent) return motion_.velocity(t);
  return motionStart_ >= 0 ? motion_.velocity(t - motionStart_) : Vec3::Zero();
}

Vec3 Wall::motionAngularVelocity(double t) const {
  if (!motion_.startsByEvent) return motion_.angularVelocity(t);
  return motionStart_ >= 0 ? motion_.angularVelocity(t - motionStart_) : Vec3::Zero();
}

void Wall::startMotion(double t) {
  motionStart_ = t;
  refreshVelocity(t);
}

void Wall::refreshVelocity(double t) {
  velocity_ = motionVelocity(t) + controlled_;
  angularVelocity_ = motionAngularVelocity(t);
}

void Wall::contacts(const Vec3& x, double range, std::vector<WallContact>& out) const {
  const std::size_t first = out.size();
  localContacts(rotation_.transpose() * (x - reference_), range, out);
  for (std::size_t k = first; k < out.size(); ++k) out[k].normal = rotation_ * out[k].normal;
}

void Wall::advance(double t, double dt) {
  const Vec3 v = motionVelocity(t + 0.5 * dt) + controlled_;
  const Vec3 w = motionAngularVelocity(t + 0.5 * dt);
  reference_ += v * dt;
  const double angle = w.norm() * dt;
  if (angle > 0) {
    rotation_ = Eigen::AngleAxisd(angle, w.normalized()).toRotationMatrix() * rotation_;
    // Re-orthonormalise now and then costs nothing here and keeps round-off from skewing the frame.
    const Eigen::JacobiSVD<Eigen::Matrix3d> svd(rotation_, Eigen::ComputeFullU | Eigen::ComputeFullV);
    rotation_ = svd.matrixU() * svd.matrixV().transpose();
  }
  velocity_ = motionVelocity(t + dt) + controlled_;
  angularVelocity_ = motionAngularVelocity(t + dt);
}

void Wall::setControlledVelocity(const Vec3& v, double t) {
  controlled_ = v;
  velocity_ = motionVelocity(t) + controlled_;
}

void Wall::saveState(BinaryWriter& out) const {
  out.put(reference_);
  for (int r = 0; r < 3; ++r) out.put(Vec3(rotation_.row(r).transpose()));
  out.put(velocity_);
  out.put(angularVelocity_);
  out.put(force);
  out.put(torque);
}

void Wall::restoreState(BinaryReader& in) {
  reference_ = in.getVec3();
  Eigen::Matrix3d rotation;
  for (int r = 0; r < 3; ++r) rotation.row(r) = in.getVec3().transpose();
  if (!rotation.allFinite() || (rotation * rotation.transpose() - Eigen::Matrix3d::Identity()).norm() > 1e-9)
    in.fail("a wall's orientation is not a rotation");
  rotation_ = rotation;
  velocity_ = in.getVec3();
  angularVelocity_ = in.getVec3();
  force = in.getVec3();
  torque = in.getVec3();
}

WallMotion WallMotion::fromParams(const Params& p) {
  return {p.vectorFunction("velocity"), p.vectorFunction("angular_velocity"), p.string("motion_starts") == "by_event"};
}

void declareMotion(Spec& s) {
  s.vectorFunction("velocity", Dimension::Velocity(), "velocity of the wall's reference point, may depend on t")
      .byDefault("0 0 0");
  s.vectorFunction("angular_velocity", Dimension::AngularVelocity(),
                   "angular velocity about the reference point, may depend on t (e.g. [0, 0, \"2*pi*min(t, 1)\"])")
      .byDefault("0 0 0");
  s.choice("motion_starts", {"at_start", "by_event"},
           "at_start: the motion's expressions are of the run's time t; by_event: the wall rests until an event's "
           "start_wall_motion, then moves with its expressions evaluated at the time since that start")
      .byDefault("at_start");
}

}  // namespace dpm
