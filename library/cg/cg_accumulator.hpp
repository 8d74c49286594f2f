#pragma once
// The time side of a coarse-graining stage: samples go in (from the running simulation or from an earlier
// run's snapshots, the same way), frames come out: one per sample (mode instantaneous) or the average of the
// samples of each window (mode average). Averaging averages the additive sums (mass, momentum, momentum flux,
// contact stress, ...); the fields are derived from the averages (the velocity is <j> / <rho>, the kinetic
// stress is about the averaged velocity).
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "cg/cg_fields.hpp"
#include "cg/cg_grid.hpp"
#include "cg/cg_kernel.hpp"
#include "cg/cg_settings.hpp"
#include "cg/cg_snapshot.hpp"

namespace dpm {

class BinaryReader;
class BinaryWriter;

struct CgFieldValues {
  std::string group;  // "" for the stage's species together, else a species' name
  const CgFieldInfo* info;
  int components;
  std::vector<double> values;  // points x components, the first resolved axis fastest
};

struct CgFrame {
  std::uint64_t number = 0;
  double time = 0;              // mean time of its samples
  double firstTime = 0, lastTime = 0;
  std::uint64_t samples = 0;
  std::vector<CgFieldValues> fields;
};

class CgAccumulator {
 public:
  explicit CgAccumulator(CgSettings settings);

  const CgSettings& settings() const { return settings_; }
  const CgGrid& grid() const { return grid_; }
  // The kernel, set by the first sample (a width in diameters needs the particles).
  const CgKernel* kernel() const { return kernel_ ? &*kernel_ : nullptr; }
  bool needsContacts() const { return layout_.needsContacts(); }
  // Whether a sample at time t falls in [start, end].
  bool wants(double t) const;
  // Adds a sample; returns the frames it completed (the sample itself, or the window before it).
  std::vector<CgFrame> add(const CgSnapshot& snapshot);
  // The last window, if it has samples.
  std::vector<CgFrame> finish();
  std::uint64_t framesDone() const { return framesDone_; }

  void saveState(BinaryWriter& out) const;
  void restoreState(BinaryReader& in);

 private:
  void setKernel(const CgSnapshot& first);
  CgFrame closeFrame();
  CgSettings settings_;
  CgGrid grid_;
  CgLayout layout_;
  std::vector<const CgFieldInfo*> fields_;
  std::vector<CgGroup> groups_;
  std::optional<CgKernel> kernel_;
  std::vector<std::vector<double>> sums_;  // per group, points x stride
  std::uint64_t samples_ = 0, framesDone_ = 0;
  long window_ = -1;  // the window being filled (mode average)
  double timeSum_ = 0, firstTime_ = 0, lastTime_ = 0;
};

}  // namespace dpm
