#include "cg/cg_settings.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "cg/cg_fields.hpp"
#include "core/diagnostics.hpp"
#include "core/text.hpp"
#include "engine/build_context.hpp"
#include "io/snapshot_schedule.hpp"
#include "params/common_specs.hpp"
#include "params/params.hpp"
#include "params/spec.hpp"

namespace dpm {
namespace {

const std::vector<std::string> kCartesianAverages = {"none", "x", "y", "z", "xy", "xz", "yz", "xyz"};
const std::vector<std::string> kCylindricalAverages = {"none", "z", "theta", "theta_z", "r_theta", "r_theta_z"};

std::vector<std::string> allAverages() {
  std::vector<std::string> all = kCartesianAverages;
  for (const auto& a : kCylindricalAverages)
    if (std::find(all.begin(), all.end(), a) == all.end()) all.push_back(a);
  return all;
}

std::vector<std::string> fieldNames() {
  std::vector<std::string> names;
  for (const auto& f : cgFieldCatalog()) names.push_back(f.name);
  return names;
}

// The temporal kernel's keys belong to mode smoothed, and it needs its width.
void readSmoothing(const Params& p, CgSettings& s, Diagnostics& errors) {
  const bool smoothed = s.mode == CgTimeMode::Smoothed;
  for (const char* key : {"time_width", "frame_interval"})
    if (p.has(key) && !smoothed)
      errors.error(p.whereOf(key), std::string("'") + key + "' is for mode: smoothed");
  if (!smoothed) return;
  if (!p.has("time_width")) {
    errors.error(p.whereOf("mode"), "mode: smoothed needs 'time_width', the temporal Gaussian's standard deviation");
    return;
  }
  s.timeWidth = p.real("time_width");
  s.timeCutoffInWidths = p.real("time_cutoff");
  s.frameInterval = p.has("frame_interval") ? p.real("frame_interval") : s.timeWidth;
  // A bound on the frames open at once (each holds a grid's sums): finer spacing only repeats the same average.
  if (s.frameInterval < s.timeWidth / 1000)
    errors.error(p.whereOf("frame_interval"), "frame_interval is less than a thousandth of time_width (" +
                                                  formatNumber(s.timeWidth) + " s): the frames would repeat each other; "
                                                  "use at least " + formatNumber(s.timeWidth / 1000) + " s");
}

// The Cartesian grid: `resolved` from `average`, the corners from min/max (default: the domain's), inside the domain.
void readCartesianGrid(const Params& p, const BuildContext& context, const std::string& average, CgSettings& s,
                       Diagnostics& errors) {
  for (int a = 0; a < 3; ++a)
    if (average == "none" || average.find(static_cast<char>('x' + a)) == std::string::npos) s.resolved.push_back(a);
  s.bounds.min = p.has("min") ? p.vector("min") : context.domain.min;
  s.bounds.max = p.has("max") ? p.vector("max") : context.domain.max;
  for (int a = 0; a < 3; ++a) {
    if (s.bounds.max[a] <= s.bounds.min[a])
      errors.error(p.whereOf("max"), "the grid's max must exceed its min along " + std::string(1, char('x' + a)));
    else if (s.bounds.min[a] < context.domain.min[a] - 1e-12 * context.domain.size()[a] ||
             s.bounds.max[a] > context.domain.max[a] + 1e-12 * context.domain.size()[a]) {
      errors.error(p.whereOf(s.bounds.min[a] < context.domain.min[a] ? "min" : "max"), "the grid does not fit the domain along " + std::string(1, char('x' + a)) + ": [" +
                                       formatNumber(s.bounds.min[a]) + ", " + formatNumber(s.bounds.max[a]) +
                                       "] m against the domain's [" + formatNumber(context.domain.min[a]) + ", " +
                                       formatNumber(context.domain.max[a]) + "] m");
    }
  }
}

}  // namespace

void declareCgKeys(Spec& s) {
  s.string("file", "base name of the stage's files in the run folder: FILE.h5, FILE_NNNNNN.vti (cylindrical: .vts) with "
                   "FILE.pvd, FILE.csv")
      .byDefault("cg");
  s.choice("kernel", {"gaussian", "lucy", "heaviside"},
           "the coarse-graining function: gaussian (width = standard deviation, cut at 'cutoff' widths), lucy "
           "(width = support radius; smooth), heaviside (width = support radius; no gradient fields)")
      .byDefault("gaussian");
  s.real("width", Dimension::Length(), "the kernel's width as a length (give this or width_in_diameters)")
      .optional()
      .in(Range::positive());
  s.real("width_in_diameters", Dimension::none(),
         "the kernel's width in mean particle diameters (the number mean of the stage's particles in its first sample)")
      .optional()
      .in(Range::positive());
  s.real("cutoff", Dimension::none(), "the Gaussian kernel's support radius, in widths (normalised over it)")
      .byDefault("3")
      .in(Range::atLeast(1));
  s.choice("coordinates", {"cartesian", "cylindrical"},
           "the grid's coordinates: cartesian (x, y, z) or cylindrical (r, theta, z about 'axis'; vectors and tensors "
           "in the local basis e_r, e_theta, e_z)")
      .byDefault("cartesian");
  s.choice("average", allAverages(),
           "the directions averaged over (their extent: the domain's, or min/max; cylindrical: the ranges); the others "
           "are resolved on the grid. cartesian: none, x, y, z, xy, xz, yz, xyz; cylindrical: none (r-theta-z), z "
           "(r-theta), theta (r-z), theta_z (r), r_theta (z), r_theta_z")
      .byDefault("none");
  s.reals("points", Dimension::none(),
          "grid points along each resolved direction, in x, y, z order (cylindrical: r, theta, z), e.g. [50] with "
          "average: xy; points sit at the centres of equal cells")
      .optional();
  s.vector("min", Dimension::Length(), "cartesian: lower corner of the grid and of the averaged range (default: the "
                                       "domain's; cylindrical grids take r_range, theta_range, z_range)")
      .optional();
  s.vector("max", Dimension::Length(), "cartesian: upper corner of the grid and of the averaged range (default: the "
                                       "domain's)")
      .optional();
  declareCgCylinderKeys(s);
  s.references("species", "species", "the species coarse-grained (default: all); held particles never are (boundary)")
      .optional();
  s.boolean("per_species", "also every field of each species on its own (datasets under the species' name)")
      .byDefault("false");
  s.choices("fields", fieldNames(), "the fields written (docs/coarse-graining.md defines each)")
      .byDefault("volume_fraction density velocity kinetic_stress contact_stress stress");
  s.choice("mode", {"instantaneous", "average", "smoothed"},
           "instantaneous: one frame per sample; average: the samples of each window averaged into one frame; "
           "smoothed: one frame every frame_interval, the samples weighted by a Gaussian in time about it")
      .byDefault("average");
  s.real("start", Dimension::Time(), "the first time sampled").byDefault("0 s").in(Range::nonNegative());
  s.real("end", Dimension::Time(), "the last time sampled (default: the end time)").optional().in(Range::positive());
  s.real("window", Dimension::Time(), "mode average: one frame per window of this length from start (default: one "
                                      "frame over start..end)")
      .optional()
      .in(Range::positive());
  s.real("time_width", Dimension::Time(),
         "mode smoothed: the temporal Gaussian's standard deviation (its weights are renormalised over the samples "
         "within time_cutoff of a frame)")
      .optional()
      .in(Range::positive());
  s.real("time_cutoff", Dimension::none(), "mode smoothed: the temporal Gaussian's reach, in time widths")
      .byDefault("3")
      .in(Range::atLeast(1));
  s.real("frame_interval", Dimension::Time(), "mode smoothed: one frame every frame_interval from start (default: "
                                              "time_width)")
      .optional()
      .in(Range::positive());
  declareScheduleKeys(s, "samples", "end_time / 100");
  s.choices("formats", {"hdf5", "vtk", "csv", "png"},
            "what is written: hdf5 (every frame, docs/coarse-graining.md), vtk (a series for ParaView: image data, or a "
            "structured grid in cylindrical coordinates), csv "
            "(one resolved direction or none), png (one resolved direction: a plot of each field's profile in the last "
            "frame, FILE_<field>.png). Default: hdf5 and csv with at most one resolved direction, hdf5 and vtk "
            "otherwise")
      .optional();
}

CgSettings readCgSettings(const Params& p, const BuildContext& context) {
  requirePlainFileName(p, "file");
  requireOneSchedule(p);
  Diagnostics errors;
  CgSettings s;
  s.where = p.where;
  s.file = p.string("file");
  const std::string& kernel = p.string("kernel");
  s.kernel = kernel == "lucy" ? CgKernelType::Lucy : kernel == "heaviside" ? CgKernelType::Heaviside
                                                                             : CgKernelType::Gaussian;
  if (p.has("width") && p.has("width_in_diameters"))
    errors.error(p.whereOf("width_in_diameters"), "give the kernel's width as 'width' or as 'width_in_diameters', not both");
  if (p.has("width")) s.width = p.real("width"), s.widthWhere = p.whereOf("width");
  if (p.has("width_in_diameters")) s.widthInDiameters = p.real("width_in_diameters"), s.widthWhere = p.whereOf("width_in_diameters");
  s.cutoffInWidths = p.real("cutoff");

  const std::string& average = p.string("average");
  s.coordinates = p.string("coordinates") == "cylindrical" ? CgCoordinates::Cylindrical : CgCoordinates::Cartesian;
  s.domain = context.domain;
  s.periodic = context.topology.periodic;
  const auto& averages = s.coordinates == CgCoordinates::Cylindrical ? kCylindricalAverages : kCartesianAverages;
  const bool averageFits = std::find(averages.begin(), averages.end(), average) != averages.end();
  if (s.coordinates == CgCoordinates::Cylindrical) {
    readCgCylinderGeometry(p, context, average, s, errors);
  } else {
    refuseCgCylinderKeys(p, errors);
    if (!averageFits)
      errors.error(p.whereOf("average"), "average: " + average + " is for coordinates: cylindrical; cartesian "
                                         "coordinates average over none, x, y, z, xy, xz, yz or xyz");
    else
      readCartesianGrid(p, context, average, s, errors);
  }
  // Averaged over every direction, the kernel is the constant 1/V: it needs no width.
  if (!p.has("width") && !p.has("width_in_diameters")) {
    if (!s.resolved.empty())
      errors.error(p.where, "the kernel's width is missing: give 'width' (a length) or 'width_in_diameters'");
    s.width = 1;
  }
  // With an average refused above, the point counts cannot be checked against it.
  if (averageFits && !s.resolved.empty() && !p.has("points"))
    errors.error(p.where, "'points' is missing: give the grid points along " + std::to_string(s.resolved.size()) +
                              " resolved direction(s) (average: " + average + ")");
  if (averageFits && p.has("points")) {
    const auto& counts = p.reals("points");
    if (counts.size() != s.resolved.size())
      errors.error(p.whereOf("points"), "'points' has " + std::to_string(counts.size()) + " counts, and average: " +
                                            average + " leaves " + std::to_string(s.resolved.size()) +
                                            " direction(s) resolved: give one count per resolved direction");
    for (double c : counts) {  // the memory the grid needs is checked with its fields (cg_accumulator.cpp)
      if (c < 1 || c != std::floor(c) || c > 1e6)
        errors.error(p.whereOf("points"), "grid point counts must be whole numbers from 1 to 1,000,000, got " + formatNumber(c));
      s.points.push_back(static_cast<long>(c));
    }
  }

  const auto& species = context.species;
  s.hasSpecies.assign(static_cast<std::size_t>(species.size()), p.has("species") ? 0 : 1);
  for (int k = 0; k < species.size(); ++k) s.speciesNames.push_back(species[k].name);
  if (p.has("species"))
    for (const auto& name : p.strings("species")) s.hasSpecies[static_cast<std::size_t>(species.index(name))] = 1;
  s.perSpecies = p.boolean("per_species");

  s.fields = p.strings("fields");
  s.fieldsWhere = p.whereOf("fields");
  for (const auto& name : s.fields) {
    const CgFieldInfo* f = findCgField(name);
    if (f && f->needsGradient && s.kernel == CgKernelType::Heaviside)
      errors.error(s.fieldsWhere, "the field '" + name + "' needs the kernel's gradient, and the heaviside kernel has "
                                  "none (it is a step): use kernel: lucy or gaussian");
  }

  const std::string& mode = p.string("mode");
  s.mode = mode == "instantaneous" ? CgTimeMode::Instantaneous : mode == "smoothed" ? CgTimeMode::Smoothed
                                                                                   : CgTimeMode::Average;
  s.start = p.real("start");
  // Without 'end', to the run's last state (which the last step may put a fraction of a step past end_time).
  s.end = p.has("end") ? p.real("end") : std::numeric_limits<double>::infinity();
  s.runEnd = context.endTime;
  if (std::min(s.end, context.endTime) < s.start)
    errors.error(p.whereOf(p.has("end") ? "end" : "start"), p.has("end") ? "'end' is before 'start'"
                                                                           : "'start' is after the end time");
  if (p.has("window")) {
    if (s.mode != CgTimeMode::Average)
      errors.error(p.whereOf("window"), "'window' is for mode: average (mode: instantaneous writes every sample)");
    s.window = p.real("window");
  }
  readSmoothing(p, s, errors);
  const bool profile = s.resolved.size() <= 1;
  s.hdf5 = true, s.vtk = !profile, s.csv = profile;
  if (p.has("formats")) {
    const auto& f = p.strings("formats");
    auto has = [&](const char* w) { return std::find(f.begin(), f.end(), w) != f.end(); };
    s.hdf5 = has("hdf5"), s.vtk = has("vtk"), s.csv = has("csv"), s.png = has("png");
    if (s.png && s.resolved.size() != 1)
      errors.error(p.whereOf("formats"), "png plots profiles: it needs exactly one resolved direction, and average: " +
                                             average + " resolves " + std::to_string(s.resolved.size()));
    if (s.csv && !profile)
      errors.error(p.whereOf("formats"), "csv holds profiles: it needs at most one resolved direction, and average: " +
                                             average + " resolves " + std::to_string(s.resolved.size()));
  }
  s.memoryBudgetBytes = context.memoryBudgetBytes;
  if (!errors.empty()) throw CaseError(errors);
  return s;
}

}  // namespace dpm
