#pragma once
// 1-D line plots rendered to an RGB image and written as PNG, with nothing to link and no font to install:
// the coarse-graining stage plots its profiles (density against height, ...) with it. Axes carry 1-2-5
// ticks with numeric labels, the axis labels and the title; a legend appears when there are several series.
// Points with a NaN or infinite x or y are skipped and break the line; a point with no drawn neighbour is
// drawn as a dot. A constant series gets a range padded around its value, a plot without data the range
// [0, 1] and the words "no data".
#include <cstddef>
#include <string>
#include <vector>

#include "io/png_image.hpp"

namespace dpm {

struct LineSeries {
  std::string label;
  std::vector<double> x, y;  // the same length, in the order the line joins them
};

struct LinePlot {
  std::string title, xLabel, yLabel;  // printable ASCII ("kg/m^3"); other bytes are drawn as '?'
  std::vector<LineSeries> series;
};

// Throws std::invalid_argument if a series' x and y differ in length (a bug in the caller: plotting the
// common part would hide it) or if the image is too small for its labels.
RgbImage renderLinePlot(const LinePlot& plot, int width = 800, int height = 500);
// renderLinePlot at its default size, written atomically (writePng).
void writeLinePlotPng(const std::string& path, const LinePlot& plot);

// What follows is what renderLinePlot computes on the way, for its tests and for callers that want to
// annotate a plot or find a point on it.

// The plot area and the data values at its edges. Pixel bounds are inclusive: the frame is drawn on them.
struct PlotFrame {
  int left = 0, top = 0, right = 0, bottom = 0;
  double xMin = 0, xMax = 1, yMin = 0, yMax = 1;
  // The pixel a data value is drawn at (clamped far outside the image for values far outside the range).
  int columnOf(double x) const;
  int rowOf(double y) const;
};
PlotFrame plotFrameFor(const LinePlot& plot, int width = 800, int height = 500);

// Series i's colour: ten hand-picked colours, then hues spread by the golden angle.
Rgb seriesColour(std::size_t index);

// Round values (1, 2 or 5 times a power of ten apart) inside [lo, hi], about `target` intervals of them.
struct AxisTicks {
  double step = 0;
  std::vector<double> values;
};
AxisTicks niceTicks(double lo, double hi, int target);
// Short labels that tell the ticks apart: "0.002", "1.5e-05", "-3". Scientific notation when the largest
// tick is 1e5 or more or below 1e-3; trailing zeros dropped.
std::vector<std::string> tickLabels(const AxisTicks& ticks);

}  // namespace dpm
