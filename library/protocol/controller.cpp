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
  if (clamped == trial) accumulated += error * dt;  // no wind-up while saturated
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

}  // namespace

void registerActuators(Catalog& catalog) {
  catalog.kind("actuator", "what a controller drives");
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
