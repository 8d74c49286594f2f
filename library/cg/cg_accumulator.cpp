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
      layout_(sumsOf(fieldsOf(settings_)), static_cast<int>(settings_.speciesNames.size())),
      fields_(fieldsOf(settings_)) {
  groups_.push_back({"", settings_.hasSpecies});
  if (settings_.perSpecies)
    for (std::size_t k = 0; k < settings_.hasSpecies.size(); ++k)
      if (settings_.hasSpecies[k]) {
        CgGroup g{settings_.speciesNames[k], std::vector<char>(settings_.hasSpecies.size(), 0)};
        g.hasSpecies[k] = 1;
        groups_.push_back(std::move(g));
      }
  // Before anything is allocated: the sums and one frame's fields, per group, against the build's budget.
  int values = layout_.stride();
  for (const CgFieldInfo* f : fields_) values += f->components < 0 ? static_cast<int>(settings_.speciesNames.size()) : f->components;
  const double bytes = 8.0 * static_cast<double>(grid_.points()) * values * static_cast<double>(groups_.size());
  const double budget = settings_.memoryBudgetBytes > 0 ? settings_.memoryBudgetBytes : kFallbackBudgetBytes;
  if (bytes > budget)
    throw CaseError(settings_.where, "this coarse-graining would need " + formatBytes(bytes) + " (" +
                                         std::to_string(grid_.points()) + " points x " + std::to_string(values) +
                                         " values x " + std::to_string(groups_.size()) + " groups), more than " +
                                         formatBytes(budget) + " (--max-memory, or the machine's): use fewer points or fields");
  sums_.assign(groups_.size(), std::vector<double>(static_cast<std::size_t>(grid_.points() * layout_.stride()), 0.0));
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
  const double cutoff = settings_.kernel == CgKernelType::Gaussian ? settings_.cutoffInWidths * width : width;
  for (const CgAxis& a : grid_.axes())
    if (a.periodic && cutoff > a.period)
      throw RunError(settings_.widthWhere.str() + ": the kernel reaches " + formatNumber(cutoff) + " m, more than the "
                     "periodic length along " + std::string(1, char('x' + a.axis)) + " (" + formatNumber(a.period) +
                     " m): a particle would meet its own images; use a smaller width");
  kernel_.emplace(settings_.kernel, width, cutoff, grid_.dims());
}

std::vector<CgFrame> CgAccumulator::add(const CgSnapshot& snapshot) {
  if (!kernel_) setKernel(snapshot);
  std::vector<CgFrame> done;
  if (settings_.mode == CgTimeMode::Average) {
    const long window = settings_.window > 0
                            ? static_cast<long>(std::floor((snapshot.time - settings_.start) / settings_.window + 1e-9))
                            : 0;
    if (samples_ > 0 && window != window_) done.push_back(closeFrame());
    window_ = window;
  }
  for (std::size_t g = 0; g < groups_.size(); ++g) accumulateCg(snapshot, groups_[g], grid_, *kernel_, layout_, sums_[g]);
  if (samples_ == 0) firstTime_ = snapshot.time;
  lastTime_ = snapshot.time;
  timeSum_ += snapshot.time;
  ++samples_;
  if (settings_.mode == CgTimeMode::Instantaneous) done.push_back(closeFrame());
  return done;
}

std::vector<CgFrame> CgAccumulator::finish() {
  std::vector<CgFrame> done;
  if (samples_ > 0) done.push_back(closeFrame());
  return done;
}

CgFrame CgAccumulator::closeFrame() {
  CgFrame frame;
  frame.number = framesDone_++;
  frame.samples = samples_;
  frame.time = timeSum_ / static_cast<double>(samples_);
  frame.firstTime = firstTime_, frame.lastTime = lastTime_;
  const double scale = 1.0 / (static_cast<double>(samples_) * grid_.averagedExtent());
  const int speciesCount = static_cast<int>(settings_.speciesNames.size());
  for (std::size_t g = 0; g < groups_.size(); ++g) {
    std::vector<double>& sums = sums_[g];
    for (double& v : sums) v *= scale;
    for (const CgFieldInfo* f : fields_) {
      CgFieldValues values{groups_[g].name, f, f->components < 0 ? speciesCount : f->components,
                           deriveCgField(*f, sums, layout_, grid_.points(), speciesCount)};
      frame.fields.push_back(std::move(values));
    }
    std::fill(sums.begin(), sums.end(), 0.0);
  }
  samples_ = 0;
  timeSum_ = 0;
  return frame;
}

void CgAccumulator::saveState(BinaryWriter& out) const {
  out.put<std::uint8_t>(kernel_ ? 1 : 0);
  out.put<double>(kernel_ ? kernel_->width() : 0.0);
  out.put<std::uint64_t>(samples_);
  out.put<std::uint64_t>(framesDone_);
  out.put<std::int64_t>(window_);
  out.put<double>(timeSum_);
  out.put<double>(firstTime_);
  out.put<double>(lastTime_);
  for (const auto& sums : sums_) out.putArray(sums);
}

void CgAccumulator::restoreState(BinaryReader& in) {
  const bool hasKernel = in.get<std::uint8_t>() != 0;
  const double width = in.get<double>();
  samples_ = in.getCount(kMaxSnapshots, "coarse-graining samples");
  framesDone_ = in.getCount(kMaxSnapshots, "coarse-graining frames");
  window_ = in.get<std::int64_t>();
  timeSum_ = in.get<double>();
  firstTime_ = in.get<double>();
  lastTime_ = in.get<double>();
  if (hasKernel && !(std::isfinite(width) && width > 0)) in.fail("the kernel width is not a length");
  kernel_.reset();
  if (hasKernel)
    kernel_.emplace(settings_.kernel, width,
                    settings_.kernel == CgKernelType::Gaussian ? settings_.cutoffInWidths * width : width, grid_.dims());
  for (auto& sums : sums_) {
    auto stored = in.getArray<double>();
    if (stored.size() != sums.size()) in.fail("the coarse-graining sums do not match the stage's grid and fields");
    sums = std::move(stored);
  }
}

}  // namespace dpm
