#include "protocol/protocol.hpp"

#include <fmt/core.h>

#include <cmath>

#include "core/diagnostics.hpp"
#include "engine/simulation.hpp"
#include "io/binary_stream.hpp"
#include "protocol/condition.hpp"

namespace dpm {

Protocol::Protocol(std::vector<std::string> measurementNames, std::vector<std::unique_ptr<Measurement>> measurements,
                   std::vector<Event> events, std::vector<Controller> controllers)
    : names_(std::move(measurementNames)), measurements_(std::move(measurements)), events_(std::move(events)),
      controllers_(std::move(controllers)) {}

void Protocol::afterStep(Simulation& s) {
  for (auto& c : controllers_)
    if (s.steps() % c.everySteps == 0)
      c.update(s, measurements_[c.measurement]->value(s), s.time(), static_cast<double>(c.everySteps) * s.settings().timeStep);
  std::vector<double> values;  // t, step, particles, then the measurements: only when a condition is due
  for (std::uint32_t k = 0; k < events_.size(); ++k) {
    Event& e = events_[k];
    if (e.fired > 0 && !e.repeat) continue;
    bool now = false;
    if (e.when) {
      if (s.steps() % e.checkEvery != 0) continue;
      if (values.empty()) {
        values = {s.time(), static_cast<double>(s.steps()), static_cast<double>(s.particles().mobile())};
        for (const auto& m : measurements_) values.push_back(m->value(s));
      }
      const bool holds = e.when->holds(values);
      now = holds && e.armed;
      e.armed = !holds;  // a repeating event fires again only after its condition was false
    } else {
      // Half a step of slack, as outputs' time triggers: round-off in t never skips or doubles it.
      now = s.time() >= e.at - 0.5 * s.settings().timeStep;  // fires once: 'repeat' needs a condition
    }
    if (!now) continue;
    ++e.fired;
    pending_.push_back(k);
    std::string what;
    for (const auto& a : e.actions) what += (what.empty() ? "" : "; ") + a->describe();
    fmt::print("event '{}' at t = {:.6g} s (step {}): {}\n", e.name, s.time(), s.steps(), what);
  }
}

std::size_t Protocol::applyPending(Simulation& s) {
  std::size_t removed = 0;
  for (const std::uint32_t k : pending_)
    for (const auto& a : events_[k].actions) removed += a->apply(s);
  pending_.clear();
  return removed;
}

void Protocol::saveState(BinaryWriter& out) const {
  out.put<std::uint64_t>(events_.size());
  for (const auto& e : events_) {
    out.put<long>(e.fired);
    out.put<std::uint8_t>(e.armed);
  }
  out.put<std::uint64_t>(pending_.size());
  for (const auto k : pending_) out.put<std::uint32_t>(k);
  for (const auto& c : controllers_) c.saveState(out);
  for (const auto& m : measurements_) m->saveState(out);
}

void Protocol::reapplyControllers(Simulation& s) const {
  for (const auto& c : controllers_)
    if (c.started) c.actuator->set(s, c.output);
}

void Protocol::restoreState(BinaryReader& in) {
  const auto n = in.get<std::uint64_t>();
  if (n != events_.size())
    in.fail("the checkpoint has " + std::to_string(n) + " events, the case " + std::to_string(events_.size()));
  for (auto& e : events_) {
    e.fired = in.get<long>();
    if (e.fired < 0) in.fail("an event fired a negative number of times");
    e.armed = in.get<std::uint8_t>() != 0;
  }
  const auto pending = in.getCount(events_.size() * 1000 + 1, "pending events");
  pending_.clear();
  for (std::uint64_t k = 0; k < pending; ++k) {
    const auto index = in.get<std::uint32_t>();
    if (index >= events_.size()) in.fail("a pending event that the case does not have");
    pending_.push_back(index);
  }
  for (auto& c : controllers_) c.restoreState(in);
  for (auto& m : measurements_) m->restoreState(in);
}

}  // namespace dpm
