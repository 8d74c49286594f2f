#pragma once
// When an output writes: every `interval` of simulated time or every `every_steps` steps (the first
// snapshot at the start), never twice in one step, and the part of that a checkpoint must keep.
// Shared by every output so that all of them offer the same two keys with the same meaning.
#include <cstdint>
#include <string>

#include "core/trigger.hpp"

namespace dpm {

class BinaryReader;
class BinaryWriter;
class Params;
class Simulation;
class Spec;

// Sanity limit for counts read back from a checkpoint (snapshots, series entries): far above any real run,
// low enough that a damaged count is refused before anything is allocated for it.
inline constexpr std::uint64_t kMaxSnapshots = 10'000'000;

class SnapshotSchedule {
 public:
  // What applies when the case gives neither key: exactly one of the two is positive.
  struct Default {
    double interval = 0;  // s
    long everySteps = 0;
  };
  SnapshotSchedule(const Params& p, Default fallback);

  // True when a snapshot falls on this step; moves the trigger on.
  bool due(const Simulation& s);
  // The same question without moving on, for preparing the step (contact recording).
  bool wouldBeDue(double time, long step, double dt) const { return trigger_.wouldBeDue(time, step, dt); }
  // True the first time a step is offered, and remembers it: the final write after the last step
  // (closeOutputs) skips the state when the last scheduled snapshot already was it.
  bool claim(long step);
  long lastStep() const { return lastStep_; }

  void saveState(BinaryWriter& out) const;
  void resume(BinaryReader& in);  // throws FormatError on values no run can have saved

 private:
  Trigger trigger_;
  long lastStep_ = -1;
};

// Declares 'interval' and 'every_steps'. `events` names what is written ("snapshots", "rows"),
// `fallback` says what applies when neither key is given.
void declareScheduleKeys(Spec& s, const std::string& events, const std::string& fallback);
// CaseError when the case gives both keys.
void requireOneSchedule(const Params& p);

}  // namespace dpm
