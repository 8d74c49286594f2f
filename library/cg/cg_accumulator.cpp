#include "cg/cg_accumulator.hpp"

#include <algorithm>
#include <cmath>

#include "core/diagnostics.hpp"
#include "core/text.hpp"
#include "engine/resource_guard.hpp"
#include "io/binary_stream.hpp"
#include "io/snapshot_schedule.hpp"

namespace dpm {
namespace {

// The budget when the machine's memory is unknown.
constexpr double kFallbackBudgetBytes = 4e9;

CgGrid gridOf(const CgSettings& s) {
  if (s.coordinates == CgCoordinates::Cylindrical) return cgCylindricalGrid(s);
  std::vector<CgAxis> axes;
  for (std::size_t k = 0; k < s.resolved.size(); ++k) {
    const int a = s.resolved[k];
    axes.push_back({a, s.bounds.min[a], s.bounds.max[a], s.points[k], s.periodic[static_cast<std::size_t>(a)],
                    s.domain.size()[a]});
  }
  return CgGrid(std::move(axes), s.bounds.min, s.bounds.max, s.periodic, s.domain.min, s.domain.size());
}

std::vector<CgSum> sumsOf(const std::vector<const CgFieldInfo*>& fields) {
  std::vector<CgSum> sums;
  for (const auto* f : fields) sums.insert(sums.end(), f->sums.begin(), f->sums.end());
  return sums;
}

std::vector<const CgFieldInfo*> fieldsOf(const CgSettings& s) {
  std::vector<const CgFieldInfo*> fields;
  for (const auto& name : s.fields) fields.push_back(findCgField(name));
  return fields;
}

}  // namespace

CgAccumulator::CgAccumulator(CgSettings settings)
    : settings_(std::move(settings)),
      grid_(gridOf(settings_)),
      cylinder_(settings_.coordinates == CgCoordinates::Cylindrical ? std::optional<CgCylinder>(settings_)
                                                                      : std::nullopt),
      fields_(fieldsOf(settings_)),
      layout_(sumsOf(fields_), static_cast<int>(settings_.speciesNames.size())) {
  groups_.push_back({"", settings_.hasSpecies});
  if (settings_.perSpecies)
    for (std::size_t k = 0; k < settings_.hasSpecies.size(); ++k)
      if (settings_.hasSpecies[k]) {
        CgGroup g{settings_.speciesNames[k], std::vector<char>(settings_.hasSpecies.size(), 0)};
        g.hasSpecies[k] = 1;
        groups_.push_back(std::move(g));
      }
  // Before anything is allocated: the open frames' sums (and a sample's, when smoothing) and one frame's
  // fields, per group, against the build's budget.
  const std::uint64_t buffers = maxOpenFrames() + (settings_.mode == CgTimeMode::Smoothed ? 1 : 0);
  double values = static_cast<double>(buffers) * layout_.stride();
  for (const CgFieldInfo* f : fields_) values += f->components < 0 ? static_cast<int>(settings_.speciesNames.size()) : f->components;
  const double bytes = 8.0 * static_cast<double>(grid_.points()) * values * static_cast<double>(groups_.size());
  const std::string what = buffers > 1 ? " (the sums of " + std::to_string(buffers) + " frames and a frame's fields)" : "";
  const double budget = settings_.memoryBudgetBytes > 0 ? settings_.memoryBudgetBytes : kFallbackBudgetBytes;
  if (bytes > budget)
    throw CaseError(settings_.where, "this coarse-graining would need " + formatBytes(bytes) + " (" +
                                         std::to_string(grid_.points()) + " points x " + formatNumber(values) +
                                         " values" + what + " x " + std::to_string(groups_.size()) + " groups), more than " +
                                         formatBytes(budget) + " (--max-memory, or the machine's): use fewer points or fields");
  if (settings_.mode == CgTimeMode::Smoothed)
    sampleSums_.assign(groups_.size(), std::vector<double>(static_cast<std::size_t>(grid_.points() * layout_.stride()), 0.0));
}

std::uint64_t CgAccumulator::maxOpenFrames() const {
  if (settings_.mode != CgTimeMode::Smoothed) return 1;
  return static_cast<std::uint64_t>(std::floor(2 * timeReach() / settings_.frameInterval)) + 2;
}

bool CgAccumulator::wants(double t) const {
  const double tolerance = 1e-9 * std::max(1.0, std::max(settings_.start, std::isfinite(settings_.end) ? settings_.end : 0.0));
  return t >= settings_.start - tolerance && t <= settings_.end + tolerance;
}

void CgAccumulator::setKernel(const CgSnapshot& first) {
  double width = settings_.width;
  if (width <= 0) {
    double sum = 0;
    std::size_t n = 0;
    for (std::size_t i = 0; i < first.size(); ++i)
      if (!first.held[i] && settings_.hasSpecies[static_cast<std::size_t>(first.species[i])]) sum += 2 * first.radius[i], ++n;
    if (n == 0)
      throw RunError(settings_.widthWhere.str() + ": width_in_diameters needs particles of the stage's species, and "
                                                  "its first sample (t = " + formatNumber(first.time) + " s) has none");
    width = settings_.widthInDiameters * sum / static_cast<double>(n);
  }
  makeKernel(width);
}

// The kernel of a width (and the cylinder's ring samples, which follow its reach). A periodic resolved axis must be
// longer than the reach.
void CgAccumulator::makeKernel(double width) {
  const double cutoff = settings_.kernel == CgKernelType::Gaussian ? settings_.cutoffInWidths * width : width;
  for (const CgAxis& a : grid_.axes())
    if (a.periodic && cutoff > a.period)
      throw RunError(settings_.widthWhere.str() + ": the kernel reaches " + formatNumber(cutoff) + " m, more than the "
                     "periodic length along " + cgAxisName(settings_, a.axis) + " (" + formatNumber(a.period) +
                     " m): a particle would meet its own images; use a smaller width");
  kernel_.emplace(settings_.kernel, width, cutoff, kernelDims());
  if (cylinder_) cylinder_->setReach(cutoff);
}

void CgAccumulator::accumulate(const CgSnapshot& snapshot, const CgGroup& group, std::vector<double>& sums) {
  if (cylinder_)
    accumulateCgCylindrical(snapshot, group, *cylinder_, grid_, *kernel_, layout_, sums);
  else
    accumulateCg(snapshot, group, grid_, *kernel_, layout_, sums);
}

CgAccumulator::OpenFrame& CgAccumulator::openFrame(long index) {
  OpenFrame frame;
  frame.index = index;
  if (spare_.empty()) {
    frame.sums.assign(groups_.size(), std::vector<double>(static_cast<std::size_t>(grid_.points() * layout_.stride()), 0.0));
  } else {
    frame.sums = std::move(spare_.back());
    spare_.pop_back();
    for (auto& sums : frame.sums) std::fill(sums.begin(), sums.end(), 0.0);
  }
  open_.push_back(std::move(frame));
  return open_.back();
}

void CgAccumulator::addToFrame(OpenFrame& frame, double weight, double time) {
  if (frame.samples == 0) frame.firstTime = time;
  frame.lastTime = time;
  frame.weight += weight;
  frame.weightedTime += weight * time;
  ++frame.samples;
}

// Windows [start + k w, start + (k + 1) w); a sample at the end of the sampled span (the stage's end or the
// run's, a fraction of a step past it at most) closes the last window rather than opening one of its own.
long CgAccumulator::windowOf(double t) const {
  const double w = settings_.window;
  long k = static_cast<long>(std::floor((t - settings_.start) / w + 1e-9));
  const double last = std::min(settings_.end, settings_.runEnd);
  if (k > 0 && std::isfinite(last) && settings_.start + static_cast<double>(k) * w >= last - 1e-9 * std::max(1.0, last)) --k;
  return k;
}

std::vector<CgFrame> CgAccumulator::add(const CgSnapshot& snapshot) {
  if (!kernel_) setKernel(snapshot);
  std::vector<CgFrame> done;
  if (settings_.mode == CgTimeMode::Smoothed) {
    addSmoothed(snapshot, done);
    return done;
  }
  // Instantaneous and average: one frame open at a time; the sample is summed straight into it.
  const long window = settings_.mode == CgTimeMode::Average && settings_.window > 0 ? windowOf(snapshot.time) : 0;
  if (!open_.empty() && open_.front().index != window) done.push_back(closeFrame(open_.front())), open_.clear();
  OpenFrame& frame = open_.empty() ? openFrame(window) : open_.front();
  for (std::size_t g = 0; g < groups_.size(); ++g) accumulate(snapshot, groups_[g], frame.sums[g]);
  addToFrame(frame, 1.0, snapshot.time);
  if (settings_.mode == CgTimeMode::Instantaneous) done.push_back(closeFrame(frame)), open_.clear();
  return done;
}

// A sample at t counts in every frame whose time t_k is within the temporal kernel's reach, with the weight
// exp(-(t - t_k)^2 / 2 tau^2); each frame is normalised by its weights' sum, so that a field constant in time
// stays exactly constant, at the ends of the sampled span too. The frames before t's reach are complete.
void CgAccumulator::addSmoothed(const CgSnapshot& snapshot, std::vector<CgFrame>& done) {
  const double t = snapshot.time, reach = timeReach(), tau = settings_.timeWidth;
  while (!open_.empty() && frameTime(open_.front().index) + reach < t) {
    done.push_back(closeFrame(open_.front()));
    open_.erase(open_.begin());
  }
  for (std::size_t g = 0; g < groups_.size(); ++g) {
    std::fill(sampleSums_[g].begin(), sampleSums_[g].end(), 0.0);
    accumulate(snapshot, groups_[g], sampleSums_[g]);
  }
  const long first = std::max(0L, static_cast<long>(std::ceil((t - reach - settings_.start) / settings_.frameInterval)));
  for (long k = first; frameTime(k) <= t + reach && frameTime(k) <= settings_.end; ++k) {
    auto it = std::find_if(open_.begin(), open_.end(), [k](const OpenFrame& f) { return f.index == k; });
    OpenFrame& frame = it != open_.end() ? *it : openFrame(k);
    const double u = (t - frameTime(k)) / tau, weight = std::exp(-0.5 * u * u);
    for (std::size_t g = 0; g < groups_.size(); ++g) {
      const std::vector<double>& sample = sampleSums_[g];
      std::vector<double>& sums = frame.sums[g];
      for (std::size_t i = 0; i < sums.size(); ++i) sums[i] += weight * sample[i];
    }
    addToFrame(frame, weight, t);
  }
}

std::vector<CgFrame> CgAccumulator::finish() {
  std::vector<CgFrame> done;
  for (OpenFrame& frame : open_)
    if (frame.samples > 0) done.push_back(closeFrame(frame));
  open_.clear();
  return done;
}

CgFrame CgAccumulator::closeFrame(OpenFrame& open) {
  CgFrame frame;
  frame.number = framesDone_++;
  frame.samples = open.samples;
  frame.time = settings_.mode == CgTimeMode::Smoothed ? frameTime(open.index) : open.weightedTime / open.weight;
  frame.firstTime = open.firstTime, frame.lastTime = open.lastTime;
  const double scale = 1.0 / (open.weight * grid_.averagedExtent());
  const int speciesCount = static_cast<int>(settings_.speciesNames.size());
  for (std::size_t g = 0; g < groups_.size(); ++g) {
    std::vector<double>& sums = open.sums[g];
    if (cylinder_)
      cylinder_->finishSums(layout_, sums, open.weight);
    else
      for (double& v : sums) v *= scale;
    for (const CgFieldInfo* f : fields_) {
      CgFieldValues values{groups_[g].name, f, f->components < 0 ? speciesCount : f->components,
                           deriveCgField(*f, sums, layout_, grid_.points(), speciesCount)};
      frame.fields.push_back(std::move(values));
    }
  }
  spare_.push_back(std::move(open.sums));
  return frame;
}

void CgAccumulator::saveState(BinaryWriter& out) const {
  out.put<std::uint8_t>(kernel_ ? 1 : 0);
  out.put<double>(kernel_ ? kernel_->width() : 0.0);
  out.put<std::uint64_t>(framesDone_);
  out.put<std::uint64_t>(open_.size());
  for (const OpenFrame& f : open_) {
    out.put<std::int64_t>(f.index);
    out.put<double>(f.weight);
    out.put<double>(f.weightedTime);
    out.put<double>(f.firstTime);
    out.put<double>(f.lastTime);
    out.put<std::uint64_t>(f.samples);
    for (const auto& sums : f.sums) out.putArray(sums);
  }
}

void CgAccumulator::restoreState(BinaryReader& in) {
  const bool hasKernel = in.get<std::uint8_t>() != 0;
  const double width = in.get<double>();
  framesDone_ = in.getCount(kMaxSnapshots, "coarse-graining frames");
  if (hasKernel && !(std::isfinite(width) && width > 0)) in.fail("the kernel width is not a length");
  kernel_.reset();
  if (hasKernel) makeKernel(width);
  open_.clear();
  const std::uint64_t openCount = in.getCount(maxOpenFrames(), "open coarse-graining frames");
  for (std::uint64_t n = 0; n < openCount; ++n) {
    OpenFrame& f = openFrame(static_cast<long>(in.get<std::int64_t>()));
    f.weight = in.get<double>();
    f.weightedTime = in.get<double>();
    f.firstTime = in.get<double>();
    f.lastTime = in.get<double>();
    f.samples = in.getCount(kMaxSnapshots, "coarse-graining samples");
    for (auto& sums : f.sums) {
      auto stored = in.getArray<double>();
      if (stored.size() != sums.size()) in.fail("the coarse-graining sums do not match the stage's grid and fields");
      sums = std::move(stored);
    }
  }
}

}  // namespace dpm
