#pragma once
// Controllers: a PID law from a measured quantity and its target (an expression of t) to an actuator, such as
// the velocity of a wall (a servo lid holding a pressure) or a conveyor's belt speed.
//   e = target(t) - measured,   u = P e + I \int e dt + D de/dt,   clamped to [limit_low, limit_high].
// Gains are physical: P in actuator units per measurement unit (m/s per N for a lid), I per second more, D per
// second less; or, with `gain_scales` {measurement: m, actuator: a, time: T}, dimensionless numbers p, i, d for
// P = p a/m, I = i a/(m T), D = d a T/m (converted once, at build time: the law is the same). The integral stops growing while the output is clamped (no wind-up). The law runs at the end of
// each `every_steps`-th step on the finished state, and its output acts from the next step on.
#include <memory>
#include <string>

#include "core/vec.hpp"
#include "expr/time_function.hpp"

namespace dpm {

class BinaryReader;
class BinaryWriter;
class Catalog;
class Simulation;

class Actuator {
 public:
  virtual ~Actuator() = default;
  virtual void set(Simulation& s, double u) const = 0;
  virtual std::string describe() const = 0;
};

struct Controller {
  std::string name;
  std::size_t measurement = 0;  // index into the protocol's measurements
  TimeFunction target;
  double proportional = 0, integral = 0, derivative = 0;
  double low = -1e300, high = 1e300;
  long everySteps = 1;
  std::unique_ptr<Actuator> actuator;
  // State (checkpointed).
  double accumulated = 0, lastError = 0, output = 0;
  bool started = false;

  // One update from the measured value at time t (dt: the time since the last update).
  void update(Simulation& s, double measured, double t, double dt);
  void saveState(BinaryWriter& out) const;
  void restoreState(BinaryReader& in);
};

void registerActuators(Catalog& catalog);

}  // namespace dpm
