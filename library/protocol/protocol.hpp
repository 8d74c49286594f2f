#pragma once
// The protocol of a run: named measurements and the events that act on the run when a time is reached or a
// condition becomes true (open a gate, cut a fill level, switch gravity). MercuryDPM writes these as C++ in a
// driver, LIGGGHTS as a script of runs; here they are declared in the case (`measurements`, `events`).
//
// When: an event's trigger is evaluated at the end of a step, on the finished state (forces, velocities and
// measurements of the same time t_k); its actions are applied in the next step where particles may change,
// after the drift and before the forces (where inserters and outflows act), so no force is ever computed
// twice and a checkpoint between the two carries the pending actions.
#include <memory>
#include <string>
#include <vector>

#include "core/vec.hpp"
#include "protocol/controller.hpp"
#include "protocol/measurement.hpp"

namespace dpm {

class BinaryReader;
class BinaryWriter;
class Simulation;

// What an event does to the run (kind 'action').
class Action {
 public:
  virtual ~Action() = default;
  // Returns how many particles it removed (they are counted where the run's particles change).
  virtual std::size_t apply(Simulation& s) const = 0;
  virtual std::string describe() const = 0;
};

class Condition;  // a muParser expression over t, step and the measurements (protocol/condition.cpp)

struct Event {
  std::string name;
  double at = -1;                          // a time (s), or -1
  std::shared_ptr<const Condition> when;   // or a condition
  long checkEvery = 1;                     // steps between evaluations of `when`
  bool repeat = false;                     // fire every time the condition becomes true again (not only once)
  std::vector<std::unique_ptr<Action>> actions;
  // State (checkpointed).
  long fired = 0;
  bool armed = true;  // a repeating event fires again once its condition has been false
};

class Protocol {
 public:
  Protocol(std::vector<std::string> measurementNames, std::vector<std::unique_ptr<Measurement>> measurements,
           std::vector<Event> events, std::vector<Controller> controllers);

  const std::vector<std::string>& measurementNames() const { return names_; }
  const std::vector<std::unique_ptr<Measurement>>& measurements() const { return measurements_; }
  const std::vector<Event>& events() const { return events_; }
  const std::vector<Controller>& controllers() const { return controllers_; }

  // At the end of a step: which events fire (logged), to act in the next step; the controllers' laws, whose
  // outputs act from the next step on.
  void afterStep(Simulation& s);
  bool hasPending() const { return !pending_.empty(); }
  // In the next step, where particles may change: applies the pending actions in firing order; returns how many
  // particles they removed.
  std::size_t applyPending(Simulation& s);

  void saveState(BinaryWriter& out) const;
  void restoreState(BinaryReader& in);
  void reapplyControllers(Simulation& s) const;  // after restoreState: the actuators as they were

 private:
  std::vector<std::string> names_;
  std::vector<std::unique_ptr<Measurement>> measurements_;
  std::vector<Event> events_;
  std::vector<Controller> controllers_;
  std::vector<std::uint32_t> pending_;  // events fired, actions not yet applied
};

void registerActions(Catalog& catalog);

}  // namespace dpm
