// The measurements of a flow: the mass flux through a plane and the shape of a flow's front.
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <unordered_map>

#include "core/diagnostics.hpp"
#include "io/binary_stream.hpp"
#include "protocol/measurement.hpp"
#include "protocol/measurement_parts.hpp"
#include "regions/region_key.hpp"
#include "registry/factory.hpp"

namespace dpm {
namespace {

// The mass that crossed a plane in the direction of its normal (minus what crossed back) per unit time, over
// the interval since the measurement was last evaluated at an earlier step, by anyone (a condition, a
// controller, the series): every particle whose centre changed side in between counts, where the segment between
// its two positions meets the plane (inside the region, if one is given). Between two evaluations a particle
// that crossed and came back is not counted, one inserted or removed in between neither. The first evaluation
// has no interval and gives 0. Evaluations within the same step give the same value.
class MassFlux final : public Measurement {
 public:
  MassFlux(const Params& p, BuildContext& c)
      : selection_(p, c), point_(p.vector("point")), normal_(p.vector("normal").normalized()),
        size_(c.domain.size()), periodic_(c.topology.periodic) {
    // Along a periodic axis the plane has images one period apart; a path crosses as many of them as the
    // integer part of its distance along the normal, in periods, changes by (periodAlongNormal_ > 0).
    for (int a = 0; a < 3; ++a)
      if (periodic_[static_cast<std::size_t>(a)] && normal_[a] != 0) periodAlongNormal_ = size_[a];
  }

  double value(const Simulation& s) const override {
    if (started_ && s.steps() == lastStep_) return lastValue_;
    const auto& p = s.particles();
    std::unordered_map<std::uint64_t, Vec3> now;
    now.reserve(p.mobile());
    double crossed = 0;
    for (std::size_t i = 0; i < p.mobile(); ++i) {
      if (!selection_.ofSpecies(p.species[i])) continue;
      const Vec3& x = p.position[i];
      now.emplace(p.id[i], x);
      const auto before = last_.find(p.id[i]);
      if (before == last_.end()) continue;
      // The path between the two evaluations: the shortest one across periodic faces (a wrap is not a flow).
      Vec3 move = x - before->second;
      for (int a = 0; a < 3; ++a)
        if (periodic_[static_cast<std::size_t>(a)]) move[a] -= size_[a] * std::round(move[a] / size_[a]);
      const double from = (before->second - point_).dot(normal_), to = from + move.dot(normal_);
      double planes = (from < 0) == (to < 0) ? 0.0 : (to >= 0 ? 1.0 : -1.0);  // crossings, signed
      double at = 0;  // the signed distance of the plane crossed from `point`, along the normal
      if (periodAlongNormal_ > 0) {
        const double a0 = std::floor(from / periodAlongNormal_), a1 = std::floor(to / periodAlongNormal_);
        planes = a1 - a0;
        at = std::max(a0, a1) * periodAlongNormal_;
      }
      if (planes == 0) continue;
      const Vec3 crossing = before->second + (at - from) / (to - from) * move - at * normal_;
      if (!selection_.inRegion(crossing)) continue;
      crossed += planes * p.mass(i);
    }
    lastValue_ = started_ ? crossed / (s.time() - lastTime_) : 0.0;
    last_ = std::move(now);
    lastTime_ = s.time(), lastStep_ = s.steps(), started_ = true;
    return lastValue_;
  }
  std::string unit() const override { return "kg/s"; }

  void saveState(BinaryWriter& out) const override {
    out.put<std::uint8_t>(started_);
    out.put(lastTime_);
    out.put(lastStep_);
    out.put(lastValue_);
    std::vector<std::uint64_t> ids;  // by id: the same state writes the same bytes
    for (const auto& entry : last_) ids.push_back(entry.first);
    std::sort(ids.begin(), ids.end());
    out.put<std::uint64_t>(ids.size());
    for (const auto id : ids) {
      out.put(id);
      out.put(last_.at(id));
    }
  }
  void restoreState(BinaryReader& in) override {
    started_ = in.getBool();
    lastTime_ = in.get<double>();
    lastStep_ = in.get<long>();
    lastValue_ = in.get<double>();
    if (!std::isfinite(lastTime_) || !std::isfinite(lastValue_)) in.fail("a mass_flux's state is not finite");
    const auto n = in.getCount(in.remaining() / (sizeof(std::uint64_t) + 3 * sizeof(double)), "mass_flux positions");
    last_.clear();
    for (std::uint64_t k = 0; k < n; ++k) {
      const auto id = in.get<std::uint64_t>();
      last_[id] = in.getVec3();
    }
  }

 private:
  Selection selection_;
  Vec3 point_, normal_;
  Vec3 size_;                           // the domain's, for the periodic axes
  std::array<bool, 3> periodic_;
  double periodAlongNormal_ = 0;        // the plane images' spacing, with the normal along a periodic axis
  // State (checkpointed): the positions and time of the last evaluation.
  mutable std::unordered_map<std::uint64_t, Vec3> last_;
  mutable double lastTime_ = 0, lastValue_ = 0;
  mutable long lastStep_ = 0;
  mutable bool started_ = false;
};

// The front line of a flow: in each bin of width `bin_width` along `bin_axis` (from the domain's lower face),
// the largest coordinate `component` of the selected particles' centres; then one statistic over the bins that
// hold a particle (NaN if none does). std, the population standard deviation, is a fingering front's amplitude.
class FrontPosition final : public Measurement {
 public:
  enum class Statistic { Max, Mean, Min, Std };
  FrontPosition(const Params& p, BuildContext& c)
      : selection_(p, c), axis_(axisOf(p)), binAxis_(axisOf(p, "bin_axis")), width_(p.real("bin_width")),
        origin_(c.domain.min[binAxis_]),
        bins_(static_cast<std::size_t>(std::ceil(c.domain.size()[binAxis_] / width_))) {
    const std::string& statistic = p.string("statistic");
    statistic_ = statistic == "max" ? Statistic::Max : statistic == "min" ? Statistic::Min
               : statistic == "mean" ? Statistic::Mean : Statistic::Std;
  }
  double value(const Simulation& s) const override {
    const auto& p = s.particles();
    std::vector<double> front(bins_, -std::numeric_limits<double>::infinity());
    selection_.forEach(s, [&](std::size_t i) {
      const double bin = std::floor((p.position[i][binAxis_] - origin_) / width_);
      if (bin < 0 || bin >= static_cast<double>(bins_)) return;  // outside the domain (outside_domain: warn)
      double& f = front[static_cast<std::size_t>(bin)];
      f = std::max(f, p.position[i][axis_]);
    });
    std::vector<double> filled;
    for (double f : front)
      if (f > -std::numeric_limits<double>::infinity()) filled.push_back(f);
    if (filled.empty()) return std::numeric_limits<double>::quiet_NaN();
    switch (statistic_) {
      case Statistic::Max: return *std::max_element(filled.begin(), filled.end());
      case Statistic::Min: return *std::min_element(filled.begin(), filled.end());
      default: break;
    }
    double mean = 0;
    for (double f : filled) mean += f;
    mean /= static_cast<double>(filled.size());
    if (statistic_ == Statistic::Mean) return mean;
    double squares = 0;
    for (double f : filled) squares += (f - mean) * (f - mean);
    return std::sqrt(squares / static_cast<double>(filled.size()));
  }
  std::string unit() const override { return "m"; }

 private:
  Selection selection_;
  int axis_, binAxis_;
  double width_, origin_;
  std::size_t bins_;
  Statistic statistic_ = Statistic::Max;
};

}  // namespace

void registerFlowMeasurements(Catalog& catalog) {
  {
    Spec s("mass_flux", "the mass crossing a plane in its normal's direction per unit time (signed: crossing back "
                        "counts negative), over the interval since the measurement's last evaluation, kg/s");
    declareName(s);
    s.references("species", "species", "only particles of these species (default: every free particle)").optional();
    regionKey(s, "region", "only crossings where a particle's path meets the plane inside this region (a window "
                           "in the plane; default: anywhere)")
        .optional();
    s.vector("point", Dimension::Length(), "a point on the plane");
    s.vector("normal", Dimension::none(), "the plane's normal, the direction counted positive (normalised)");
    Factory<Measurement>::add(catalog, "measurement", std::move(s), [](const Params& p, BuildContext& c) {
      const Vec3 n = p.vector("normal");
      if (!(n.norm() > 0)) throw CaseError(p.whereOf("normal"), "the normal must not be zero");
      int periodicAxes = 0, oblique = 0;
      for (int a = 0; a < 3; ++a) {
        periodicAxes += c.topology.periodic[static_cast<std::size_t>(a)] && n[a] != 0;
        oblique += n[a] != 0;
      }
      if (periodicAxes > 0 && oblique > 1)
        throw CaseError(p.whereOf("normal"), "a plane with a periodic axis in its normal must be normal to that axis "
                                             "(its images one period apart would otherwise not be planes of the "
                                             "domain): give a coordinate direction");
      return std::make_unique<MassFlux>(p, c);
    });
  }
  {
    Spec s("front_position", "a flow's front line: the largest coordinate 'component' of the selected particles in "
                             "each bin along 'bin_axis', then a statistic over the bins that hold particles "
                             "(std: a fingering front's amplitude), m (NaN if no bin holds one)");
    declareName(s);
    declareSelection(s);
    declareComponent(s);
    s.choice("bin_axis", {"x", "y", "z"}, "the axis along the front, cut into bins from the domain's lower face");
    s.real("bin_width", Dimension::Length(), "the width of a bin along 'bin_axis' (a few particle diameters)")
        .in(Range::positive());
    s.choice("statistic", {"max", "mean", "min", "std"}, "what of the bins' fronts is reported").byDefault("max");
    Factory<Measurement>::add(catalog, "measurement", std::move(s), [](const Params& p, BuildContext& c) {
      if (p.string("bin_axis") == p.string("component"))
        throw CaseError(p.whereOf("bin_axis"), "'bin_axis' must differ from 'component' (the front is along one "
                                               "axis, its position along another)");
      if (c.domain.size()[axisOf(p, "bin_axis")] / p.real("bin_width") > 1e7)
        throw CaseError(p.whereOf("bin_width"), "more than 10 million bins across the domain: a wider 'bin_width'");
      return std::make_unique<FrontPosition>(p, c);
    });
  }
}

}  // namespace dpm
