#include "protocol/controller.hpp"

#include <algorithm>
#include <cmath>

#include "core/diagnostics.hpp"
#include "engine/build_context.hpp"
#include "engine/simulation.hpp"
#include "io/binary_stream.hpp"
#include "params/common_specs.hpp"
#include "registry/factory.hpp"

namespace dpm {

void Controller::update(Simulation& s, double measured, double t, double dt) {
  const double error = target(t) - measured;
  const double rate = started && dt > 0 ? (error - lastError) / dt : 0;
  const double trial = proportional * error + integral * (accumulated + error * dt) + derivative * rate;
  const double clamped = std::clamp(trial, low, high);
  // No wind-up: the integral does not grow further past a limit, but it does grow back towards the range (with
  // limits that exclude 0, freezing it whenever the output is clamped would hold the output at a limit forever).
  const double step = integral * error * dt;
  const bool windsUp = (trial > high && step > 0) || (trial < low && step < 0);
  if (!windsUp) accumulated += error * dt;
  lastError = error;
  started = true;
  output = clamped;
  actuator->set(s, output);
}

void Controller::saveState(BinaryWriter& out) const {
  out.put(accumulated);
  out.put(lastError);
  out.put(output);
  out.put<std::uint8_t>(started);
}

void Controller::restoreState(BinaryReader& in) {
  accumulated = in.get<double>();
  lastError = in.get<double>();
  output = in.get<double>();
  started = in.get<std::uint8_t>() != 0;
  if (!std::isfinite(accumulated) || !std::isfinite(lastError) || !std::isfinite(output))
    in.fail("a controller's state is not finite");
}

namespace {

// The wall moves with the prescribed motion plus u along `direction` (a unit vector).
class WallVelocity final : public Actuator {
 public:
  WallVelocity(std::size_t wall, const Vec3& direction) : wall_(wall), direction_(direction) {}
  void set(Simulation& s, double u) const override { s.setControlledWallVelocity(wall_, u * direction_); }
  std::string describe() const override { return "walls[" + std::to_string(wall_) + "] velocity"; }

 private:
  std::size_t wall_;
  Vec3 direction_;
};

// A conveyor's belt speed (motion/held_motions.cpp) is u from the next step on, in place of its 'speed'.
class ConveyorSpeed final : public Actuator {
 public:
  explicit ConveyorSpeed(std::size_t motion) : motion_(motion) {}
  void set(Simulation& s, double u) const override { s.setControlledMotionSpeed(motion_, u); }
  std::string describe() const override { return "motions[" + std::to_string(motion_) + "] belt speed"; }

 private:
  std::size_t motion_;
};

}  // namespace

void registerActuators(Catalog& catalog) {
  catalog.kind("actuator", "what a controller drives");
  {
    Spec s("conveyor_speed", "the belt speed of a conveyor motion, in place of its 'speed' once the controller has "
                             "run (a moving-bed channel's belt), m/s");
    s.integer("motion", "the conveyor, by its index in 'motions' (from 0)").in(Range::nonNegative());
    Factory<Actuator>::add(catalog, "actuator", std::move(s), [](const Params& p, BuildContext& c) -> std::unique_ptr<Actuator> {
      const auto motion = static_cast<std::size_t>(p.integer("motion"));
      if (motion >= c.motionTypes.size())
        throw CaseError(p.whereOf("motion"), "there is no motion " + std::to_string(motion) + ": the case has " +
                                                 std::to_string(c.motionTypes.size()) + " motions (indices from 0)");
      if (c.motionTypes[motion] != "conveyor")
        throw CaseError(p.whereOf("motion"), "motions[" + std::to_string(motion) + "] is a '" + c.motionTypes[motion] +
                                                 "' motion, not a conveyor: only a conveyor has a belt speed to set");
      return std::make_unique<ConveyorSpeed>(motion);
    });
  }
  Spec s("wall_velocity", "the velocity of a wall along a direction, added to its prescribed motion (a servo lid)");
  declareWallIndex(s);
  s.vector("direction", Dimension::none(), "the direction of the controlled velocity (normalised)");
  Factory<Actuator>::add(catalog, "actuator", std::move(s), [](const Params& p, BuildContext& c) -> std::unique_ptr<Actuator> {
    const std::size_t wall = c.wallIndex(p);
    if (!(p.vector("direction").norm() > 0)) throw CaseError(p.whereOf("direction"), "the direction must not be zero");
    return std::make_unique<WallVelocity>(wall, p.vector("direction").normalized());
  });
}

}  // namespace dpm
