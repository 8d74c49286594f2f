#include "cg/cg_profile_plots.hpp"

#include <cmath>

#include "cg/cg_writers.hpp"
#include "core/text.hpp"
#include "io/line_plot.hpp"

namespace dpm {
namespace {

// The components drawn: a tensor's symmetric part's six (the other three repeat them, or nearly), all others.
std::vector<int> componentsDrawn(const CgFieldValues& f) {
  if (f.components == 9) return {0, 4, 8, 1, 2, 5};
  std::vector<int> all;
  for (int c = 0; c < f.components; ++c) all.push_back(c);
  return all;
}

LinePlot plotOf(const CgSettings& settings, const CgGrid& grid, const CgFrame& frame, const CgFieldValues& f) {
  const CgAxis& axis = grid.axes().at(0);
  LinePlot plot;
  plot.title = settings.file + ": " + cgValueName(f) + ", t = " + formatNumber(frame.time) + " s (" +
               std::to_string(frame.samples) + (frame.samples == 1 ? " sample)" : " samples)");
  plot.xLabel = std::string(cgAxisName(settings, axis.axis)) + " (" + cgAxisUnit(settings, axis.axis) + ")";
  plot.yLabel = f.info->name + (f.info->unit.empty() || f.info->unit == "1" ? "" : " (" + f.info->unit + ")");
  const auto names = cgComponentNames(f, settings);
  for (int c : componentsDrawn(f)) {
    LineSeries line;
    line.label = names[static_cast<std::size_t>(c)].empty() ? f.info->name : names[static_cast<std::size_t>(c)];
    for (long k = 0; k < grid.points(); ++k) {
      line.x.push_back(axis.coordinate(k));
      line.y.push_back(f.values[static_cast<std::size_t>(k * f.components + c)]);
    }
    plot.series.push_back(std::move(line));
  }
  return plot;
}

}  // namespace

std::vector<std::filesystem::path> writeCgProfilePlots(const std::filesystem::path& folder, const CgSettings& settings,
                                                       const CgGrid& grid, const CgFrame& frame) {
  std::vector<std::filesystem::path> files;
  for (const CgFieldValues& f : frame.fields) {
    const auto path = folder / (settings.file + "_" + cgValueName(f) + ".png");
    writeLinePlotPng(path.string(), plotOf(settings, grid, frame, f));
    files.push_back(path);
  }
  return files;
}

std::string cgProfilePlotPattern(const CgSettings& settings) { return settings.file + "_*.png"; }

}  // namespace dpm
