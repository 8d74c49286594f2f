#include "io/snapshot_schedule.hpp"

#include <cmath>

#include "core/diagnostics.hpp"
#include "engine/simulation.hpp"
#include "io/binary_stream.hpp"
#include "params/params.hpp"
#include "params/spec.hpp"

namespace dpm {
namespace {

Trigger makeTrigger(const Params& p, SnapshotSchedule::Default fallback) {
  if (p.has("every_steps")) return Trigger::everySteps(static_cast<long>(p.integer("every_steps")));
  if (p.has("interval")) return Trigger::everyTime(p.real("interval"));
  return fallback.everySteps > 0 ? Trigger::everySteps(fallback.everySteps) : Trigger::everyTime(fallback.interval);
}

}  // namespace

SnapshotSchedule::SnapshotSchedule(const Params& p, Default fallback) : trigger_(makeTrigger(p, fallback)) {}

bool SnapshotSchedule::due(const Simulation& s) { return trigger_.due(s.time(), s.steps(), s.settings().timeStep); }

bool SnapshotSchedule::claim(long step) {
  if (step == lastStep_) return false;
  lastStep_ = step;
  return true;
}

void SnapshotSchedule::saveState(BinaryWriter& out) const {
  out.put<double>(trigger_.nextTime());
  out.put<std::int64_t>(lastStep_);
}

void SnapshotSchedule::resume(BinaryReader& in) {
  const auto next = in.get<double>();
  const auto last = in.get<std::int64_t>();
  if (!std::isfinite(next) || next < 0) in.fail("the time of the next snapshot is not a time (" + std::to_string(next) + ")");
  if (last < -1) in.fail("the step of the last snapshot is negative (" + std::to_string(last) + ")");
  trigger_.setNextTime(next);
  lastStep_ = static_cast<long>(last);
}

void declareScheduleKeys(Spec& s, const std::string& events, const std::string& fallback) {
  s.real("interval", Dimension::Time(), "simulated time between " + events + " (default: " + fallback + ")")
      .optional()
      .in(Range::positive());
  s.integer("every_steps", "steps between " + events + ", instead of 'interval'").optional().in(Range::atLeast(1));
}

void requireOneSchedule(const Params& p) {
  if (p.has("interval") && p.has("every_steps"))
    throw CaseError(p.whereOf("every_steps"), "give either 'interval' or 'every_steps', not both");
}

}  // namespace dpm
