// The held motions a case can name (kind 'motion'): fixed, rigid (translation and rotation of the whole
// group, as walls move) and conveyor (a belt along a direction, wrapping around).
#include <Eigen/Geometry>
#include <optional>

#include "core/diagnostics.hpp"
#include "core/text.hpp"
#include "engine/build_context.hpp"
#include "expr/time_function.hpp"
#include "io/binary_stream.hpp"
#include "motion/held_motion.hpp"
#include "particles/particle_store.hpp"
#include "registry/factory.hpp"

namespace dpm {
namespace {

class FixedMotion final : public HeldMotion {
 public:
  bool moves() const override { return false; }
  void move(ParticleStore&, std::size_t) const override {}
  void setVelocity(ParticleStore& p, std::size_t i, double) const override {
    p.velocity[i].setZero();
    p.angularVelocity[i].setZero();
  }
  std::string describe() const override { return "fixed"; }
};

// The group moves as one rigid body: its reference point with `velocity`, the body turning with
// `angular_velocity` about that point; the same midpoint rule as walls (walls/wall.cpp), so that particles
// glued to a moving wall stay on it.
class RigidMotion final : public HeldMotion {
 public:
  RigidMotion(const Params& p)
      : reference_(p.vector("centre")), velocity_(p.vectorFunction("velocity")),
        angularVelocity_(p.vectorFunction("angular_velocity")) {}
  bool moves() const override { return true; }
  void begin(double t, double dt) override {
    const Vec3 w = angularVelocity_(t + 0.5 * dt);
    const double angle = w.norm() * dt;
    step_ = angle > 0 ? Eigen::AngleAxisd(angle, w.normalized()).toRotationMatrix() : Eigen::Matrix3d::Identity();
    from_ = reference_;
    reference_ += dt * velocity_(t + 0.5 * dt);
    v_ = velocity_(t + dt);
    w_ = angularVelocity_(t + dt);
  }
  void move(ParticleStore& p, std::size_t i) const override {
    p.position[i] = reference_ + step_ * (p.position[i] - from_);
    p.velocity[i] = v_ + w_.cross(p.position[i] - reference_);
    p.angularVelocity[i] = w_;
  }
  void setVelocity(ParticleStore& p, std::size_t i, double t) const override {
    p.angularVelocity[i] = angularVelocity_(t);
    p.velocity[i] = velocity_(t) + p.angularVelocity[i].cross(p.position[i] - reference_);
  }
  std::string describe() const override {
    return "rigid motion about " + formatVector(reference_) + " m";
  }
  void saveState(BinaryWriter& out) const override { out.put(reference_); }
  void restoreState(BinaryReader& in) override {
    reference_ = in.getVec3();
    if (!reference_.allFinite()) in.fail("the reference point of a rigid motion is not finite");
  }

 private:
  Vec3 reference_;
  TimeVector velocity_, angularVelocity_;
  Eigen::Matrix3d step_ = Eigen::Matrix3d::Identity();
  Vec3 from_ = Vec3::Zero(), v_ = Vec3::Zero(), w_ = Vec3::Zero();
};

// A belt: the particles slide along `direction` at `speed`; with `wrap`, a particle whose coordinate along
// the direction passes its end re-enters at its start (a belt that goes round), so a short belt drags forever.
class ConveyorMotion final : public HeldMotion {
 public:
  ConveyorMotion(const Params& p, const Vec3& direction) : direction_(direction), speed_(p.function("speed")) {
    if (p.has("wrap")) {
      const auto& range = p.reals("wrap");
      wrapFrom_ = range[0], wrapTo_ = range[1];
      wraps_ = true;
    }
  }
  bool moves() const override { return true; }
  void begin(double t, double dt) override {
    shift_ = dt * speedAt(t + 0.5 * dt) * direction_;
    velocity_ = speedAt(t + dt) * direction_;
  }
  void move(ParticleStore& p, std::size_t i) const override {
    Vec3& x = p.position[i];
    x += shift_;
    if (wraps_) {
      const double length = wrapTo_ - wrapFrom_, s = x.dot(direction_);
      if (s >= wrapTo_ || s < wrapFrom_) x -= length * std::floor((s - wrapFrom_) / length) * direction_;
    }
    p.velocity[i] = velocity_;
    p.angularVelocity[i].setZero();
  }
  void setVelocity(ParticleStore& p, std::size_t i, double t) const override {
    p.velocity[i] = speedAt(t) * direction_;
    p.angularVelocity[i].setZero();
  }
  std::string describe() const override { return "conveyor along " + formatVector(direction_); }
  // A controller's speed replaces 'speed' (the checkpoint does not carry it: the protocol sets it again).
  void setControlledSpeed(double speed) override { controlled_ = speed; }

 private:
  Vec3 direction_;
  TimeFunction speed_;
  bool wraps_ = false;
  double wrapFrom_ = 0, wrapTo_ = 0;
  Vec3 shift_ = Vec3::Zero(), velocity_ = Vec3::Zero();
  std::optional<double> controlled_;

  double speedAt(double t) const { return controlled_ ? *controlled_ : speed_(t); }
};

void declareSpecies(Spec& s) {
  s.references("species", "species", "the species whose particles this motion holds (one name or a list)");
}

}  // namespace

void registerHeldMotions(Catalog& catalog) {
  catalog.kind("motion", "held particles: fixed, or moved by a prescribed motion; they are not integrated");
  {
    Spec s("fixed", "the particles stay where they were created, at rest (a rough base, a rough wall)");
    declareSpecies(s);
    Factory<HeldMotion>::add(catalog, "motion", std::move(s),
                             [](const Params&, BuildContext&) { return std::make_unique<FixedMotion>(); });
  }
  {
    Spec s("rigid", "the particles move together as one rigid body, as walls move: a translation of the reference "
                    "point 'centre' and a rotation about it (a rough drum wall turning with the drum)");
    declareSpecies(s);
    s.vector("centre", Dimension::Length(), "the reference point at t = 0 (on the axis of a rotation)")
        .byDefault("0 0 0");
    s.vectorFunction("velocity", Dimension::Velocity(), "velocity of the reference point, may depend on t")
        .byDefault("0 0 0");
    s.vectorFunction("angular_velocity", Dimension::AngularVelocity(),
                     "angular velocity about the reference point, may depend on t (e.g. [0, \"2*pi*min(t, 1)\", 0])")
        .byDefault("0 0 0");
    Factory<HeldMotion>::add(catalog, "motion", std::move(s),
                             [](const Params& p, BuildContext&) { return std::make_unique<RigidMotion>(p); });
  }
  {
    Spec s("conveyor", "the particles slide along a direction at a speed (a belt of particles), optionally "
                       "wrapping around so that a short belt runs forever");
    declareSpecies(s);
    s.vector("direction", Dimension::none(), "the belt's direction (normalised)");
    s.function("speed", Dimension::Velocity(), "the belt's speed along 'direction', may depend on t");
    s.reals("wrap", Dimension::Length(),
            "[start, end]: a particle whose coordinate along the direction reaches 'end' re-enters at 'start' "
            "(leave out for a belt that does not wrap)")
        .optional()
        .count(2);
    Factory<HeldMotion>::add(catalog, "motion", std::move(s), [](const Params& p, BuildContext&) {
      const Vec3 d = p.vector("direction");
      if (!(d.norm() > 0)) throw CaseError(p.whereOf("direction"), "the belt's direction must not be zero");
      if (p.has("wrap") && !(p.reals("wrap")[1] > p.reals("wrap")[0]))
        throw CaseError(p.whereOf("wrap"), "'wrap' is [start, end] with end > start");
      return std::make_unique<ConveyorMotion>(p, d.normalized());
    });
  }
}

}  // namespace dpm
