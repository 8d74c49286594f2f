#pragma once
// The time side of a coarse-graining stage: samples go in (from the running simulation or from an earlier
// run's snapshots, the same way), frames come out: one per sample (mode instantaneous), the average of the
// samples of each window (mode average), or a Gaussian-weighted average of the samples about each frame's time
// (mode smoothed). Averaging averages the additive sums (mass, momentum, momentum flux, contact stress, ...);
// the fields are derived from the averages (the velocity is <j> / <rho>, the kinetic stress is about the
// averaged velocity).
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "cg/cg_cylinder.hpp"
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
  double time = 0;              // mean time of its samples (mode smoothed: the time it is centred on)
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
  // The frames still open, if they have samples.
  std::vector<CgFrame> finish();
  std::uint64_t framesDone() const { return framesDone_; }

  void saveState(BinaryWriter& out) const;
  void restoreState(BinaryReader& in);

 private:
  // A frame being summed: its samples' weighted sums per group (points x stride).
  struct OpenFrame {
    long index = 0;  // the window (mode average) or the frame's number (mode smoothed)
    double weight = 0, weightedTime = 0;  // sum of the samples' weights, and of weight x time
    double firstTime = 0, lastTime = 0;
    std::uint64_t samples = 0;
    std::vector<std::vector<double>> sums;
  };
  void setKernel(const CgSnapshot& first);
  void makeKernel(double width);
  int kernelDims() const { return cylinder_ ? cylinder_->kernelDims() : grid_.dims(); }
  void accumulate(const CgSnapshot& snapshot, const CgGroup& group, std::vector<double>& sums);
  OpenFrame& openFrame(long index);
  long windowOf(double t) const;  // mode average with a window
  void addToFrame(OpenFrame& frame, double weight, double time);
  void addSmoothed(const CgSnapshot& snapshot, std::vector<CgFrame>& done);
  // Derives the frame's fields; its sums go back to spare_ for the next frame.
  CgFrame closeFrame(OpenFrame& frame);
  double frameTime(long index) const { return settings_.start + static_cast<double>(index) * settings_.frameInterval; }
  // How many frames can be open at once: one, or those within a sample's reach in time (mode smoothed).
  std::uint64_t maxOpenFrames() const;
  double timeReach() const { return settings_.timeCutoffInWidths * settings_.timeWidth; }

  CgSettings settings_;
  CgGrid grid_;
  std::optional<CgCylinder> cylinder_;
  std::vector<const CgFieldInfo*> fields_;
  CgLayout layout_;
  std::vector<CgGroup> groups_;
  std::optional<CgKernel> kernel_;
  std::vector<OpenFrame> open_;  // in time order; mode smoothed has one per frame time within reach
  std::vector<std::vector<double>> sampleSums_;  // mode smoothed: one sample's sums per group, then weighted into frames
  // The sums of closed frames, reused by the next ones: a frame per sample (mode instantaneous) must not allocate
  // and fault in a whole grid's sums each time.
  std::vector<std::vector<std::vector<double>>> spare_;
  std::uint64_t framesDone_ = 0;
};

}  // namespace dpm
