#include "io/line_plot.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "io/bitmap_font.hpp"

namespace dpm {

namespace {

constexpr Rgb kInk{0, 0, 0};
constexpr Rgb kGrid{228, 228, 228};
constexpr Rgb kMuted{120, 120, 120};  // "no data", "+N more", the legend's border
constexpr Rgb kPaper{255, 255, 255};

// Sizes in pixels, all multiples of the text scale so that a larger image is the same plot, enlarged.
struct Style {
  int text;        // scale of tick labels, axis labels and legend
  int title;       // scale of the title
  int pad;         // blank border around the whole plot
  int gap;         // between a label and what it labels
  int tickLength;
  int lineWidth;
};

Style styleFor(int width, int height) {
  // A 5x7 glyph at scale 1 is too small to read on a 800x500 plot; 250 pixels a scale step gives 2 there.
  const int s = std::max(1, std::min(width, height) / 250);
  return {s, s + 1, 5 * s, 3 * s, 3 * s, s};
}

bool isDrawn(const LineSeries& series, std::size_t i) {
  return std::isfinite(series.x[i]) && std::isfinite(series.y[i]);
}

struct Range {
  double lo, hi;
};

// The data range with a margin, so that no point lies on the frame where it would be hidden. A range too
// narrow to put ticks in at double precision (a constant series) is widened around its centre instead.
Range paddedRange(bool any, double lo, double hi) {
  if (!any) lo = 0, hi = 1;  // nothing to show: a unit range, padded like any other
  const double span = hi - lo;
  if (!(span > 1e-9 * std::max(std::fabs(lo), std::fabs(hi)))) {
    const double centre = lo / 2 + hi / 2;
    const double half = centre == 0 ? 1 : 0.1 * std::fabs(centre);
    return {centre - half, centre + half};
  }
  const double margin = std::isfinite(span) ? 0.04 * span : 0;
  return {lo - margin, hi + margin};
}

struct Layout {
  Style style;
  PlotFrame frame;
  AxisTicks xTicks, yTicks;
  bool hasData = false;
};

int widestLabel(const std::vector<std::string>& labels, int scale) {
  int widest = 0;
  for (const auto& label : labels) widest = std::max(widest, textWidth(label, scale));
  return widest;
}

Layout layoutFor(const LinePlot& plot, int width, int height) {
  Layout layout;
  double xLo = INFINITY, xHi = -INFINITY, yLo = INFINITY, yHi = -INFINITY;
  for (const auto& series : plot.series) {
    if (series.x.size() != series.y.size())
      throw std::invalid_argument("line plot '" + plot.title + "': series '" + series.label + "' has " +
                                  std::to_string(series.x.size()) + " x values and " +
                                  std::to_string(series.y.size()) + " y values");
    for (std::size_t i = 0; i < series.x.size(); ++i) {
      if (!isDrawn(series, i)) continue;
      layout.hasData = true;
      xLo = std::min(xLo, series.x[i]);
      xHi = std::max(xHi, series.x[i]);
      yLo = std::min(yLo, series.y[i]);
      yHi = std::max(yHi, series.y[i]);
    }
  }
  const Range xRange = paddedRange(layout.hasData, xLo, xHi);
  const Range yRange = paddedRange(layout.hasData, yLo, yHi);

  const Style st = styleFor(width, height);
  layout.style = st;
  const int labelHeight = textHeight(st.text);
  PlotFrame& f = layout.frame;
  f.xMin = xRange.lo;
  f.xMax = xRange.hi;
  f.yMin = yRange.lo;
  f.yMax = yRange.hi;
  // Without a title, half a label of room above the frame: the top y tick label is centred on its tick.
  f.top = st.pad + (plot.title.empty() ? labelHeight / 2 : textHeight(st.title) + 2 * st.gap);
  f.bottom = height - 1 - st.pad - (plot.xLabel.empty() ? 0 : labelHeight + 2 * st.gap) - labelHeight - st.gap -
             st.tickLength;
  // y first: its labels' width decides where the plot area starts, and so how wide it is.
  const int plotHeight = f.bottom - f.top;
  layout.yTicks = niceTicks(f.yMin, f.yMax, std::clamp(plotHeight / (30 * st.text), 2, 10));
  f.left = st.pad + (plot.yLabel.empty() ? 0 : labelHeight + 2 * st.gap) +
           widestLabel(tickLabels(layout.yTicks), st.text) + st.gap + st.tickLength;
  f.right = width - 1 - 2 * st.pad;  // the extra pad holds half of a last x label at the right edge
  const int plotWidth = f.right - f.left;
  if (plotWidth < 20 || plotHeight < 20)
    throw std::invalid_argument("a " + std::to_string(width) + "x" + std::to_string(height) +
                                " image is too small for a line plot with its labels");
  // As many x ticks as fit with their labels at least two characters apart.
  for (int target = std::clamp(plotWidth / (40 * st.text), 1, 10); target >= 1; --target) {
    layout.xTicks = niceTicks(f.xMin, f.xMax, target);
    const double spacing = layout.xTicks.step / (f.xMax - f.xMin) * plotWidth;
    if (widestLabel(tickLabels(layout.xTicks), st.text) + 2 * kGlyphAdvance * st.text <= spacing) break;
  }
  return layout;
}

// Inclusive pixel bounds that drawing stays inside.
struct Clip {
  int left, top, right, bottom;
};

void fillRect(RgbImage& image, int x0, int y0, int x1, int y1, Rgb colour) {
  for (int y = y0; y <= y1; ++y)
    for (int x = x0; x <= x1; ++x) image.set(x, y, colour);
}

void strokeRect(RgbImage& image, int x0, int y0, int x1, int y1, Rgb colour) {
  fillRect(image, x0, y0, x1, y0, colour);
  fillRect(image, x0, y1, x1, y1, colour);
  fillRect(image, x0, y0, x0, y1, colour);
  fillRect(image, x1, y0, x1, y1, colour);
}

// A square pen `size` pixels wide whose top-left quarter holds the point, so that the pixel a point maps to
// is always painted.
void stamp(RgbImage& image, int x, int y, int size, Rgb colour, const Clip& clip) {
  const int x0 = std::max(x - (size - 1) / 2, clip.left), x1 = std::min(x + size / 2, clip.right);
  const int y0 = std::max(y - (size - 1) / 2, clip.top), y1 = std::min(y + size / 2, clip.bottom);
  fillRect(image, x0, y0, x1, y1, colour);
}

// Bresenham: every pixel of the line from (x0, y0) to (x1, y1), both ends included.
void drawLine(RgbImage& image, int x0, int y0, int x1, int y1, int size, Rgb colour, const Clip& clip) {
  const int dx = std::abs(x1 - x0), dy = -std::abs(y1 - y0);
  const int sx = x0 < x1 ? 1 : -1, sy = y0 < y1 ? 1 : -1;
  int err = dx + dy;
  for (;;) {
    stamp(image, x0, y0, size, colour, clip);
    if (x0 == x1 && y0 == y1) return;
    const int e2 = 2 * err;
    if (e2 >= dy) {
      err += dy;
      x0 += sx;
    }
    if (e2 <= dx) {
      err += dx;
      y0 += sy;
    }
  }
}

void drawSeries(RgbImage& image, const LineSeries& series, Rgb colour, const Layout& layout) {
  const PlotFrame& f = layout.frame;
  const Clip inside{f.left + 1, f.top + 1, f.right - 1, f.bottom - 1};
  const int pen = layout.style.lineWidth;
  const std::size_t n = series.x.size();
  for (std::size_t i = 0; i < n; ++i) {
    if (!isDrawn(series, i)) continue;
    const int x = f.columnOf(series.x[i]), y = f.rowOf(series.y[i]);
    const bool joinsPrevious = i > 0 && isDrawn(series, i - 1);
    const bool joinsNext = i + 1 < n && isDrawn(series, i + 1);
    if (joinsPrevious)
      drawLine(image, f.columnOf(series.x[i - 1]), f.rowOf(series.y[i - 1]), x, y, pen, colour, inside);
    else if (!joinsNext)
      stamp(image, x, y, 3 * pen, colour, inside);  // alone between gaps: a line of one point is a dot
  }
}

void drawAxes(RgbImage& image, const Layout& layout) {
  const PlotFrame& f = layout.frame;
  const Style& st = layout.style;
  const auto xLabels = tickLabels(layout.xTicks);
  for (std::size_t i = 0; i < layout.xTicks.values.size(); ++i) {
    const int x = f.columnOf(layout.xTicks.values[i]);
    fillRect(image, x, f.bottom + 1, x, f.bottom + st.tickLength, kInk);
    const int w = textWidth(xLabels[i], st.text);
    // Centred under the tick, but kept inside the image.
    const int left = std::clamp(x - w / 2, 0, std::max(0, image.width() - w));
    drawText(image, left, f.bottom + st.tickLength + st.gap, xLabels[i], st.text, kInk);
  }
  const auto yLabels = tickLabels(layout.yTicks);
  for (std::size_t i = 0; i < layout.yTicks.values.size(); ++i) {
    const int y = f.rowOf(layout.yTicks.values[i]);
    fillRect(image, f.left - st.tickLength, y, f.left - 1, y, kInk);
    const int w = textWidth(yLabels[i], st.text);
    drawText(image, f.left - st.tickLength - st.gap - w, y - capHeight(st.text) / 2, yLabels[i], st.text, kInk);
  }
}

void drawGrid(RgbImage& image, const Layout& layout) {
  const PlotFrame& f = layout.frame;
  for (const double x : layout.xTicks.values) fillRect(image, f.columnOf(x), f.top, f.columnOf(x), f.bottom, kGrid);
  for (const double y : layout.yTicks.values) fillRect(image, f.left, f.rowOf(y), f.right, f.rowOf(y), kGrid);
}

void drawTitleAndAxisLabels(RgbImage& image, const LinePlot& plot, const Layout& layout) {
  const PlotFrame& f = layout.frame;
  const Style& st = layout.style;
  const auto centred = [&](int middle, int size, int extent) {
    return std::clamp(middle - size / 2, 0, std::max(0, extent - size));
  };
  if (!plot.title.empty())
    drawText(image, centred((f.left + f.right) / 2, textWidth(plot.title, st.title), image.width()), st.pad,
             plot.title, st.title, kInk);
  if (!plot.xLabel.empty())
    drawText(image, centred((f.left + f.right) / 2, textWidth(plot.xLabel, st.text), image.width()),
             image.height() - st.pad - textHeight(st.text), plot.xLabel, st.text, kInk);
  if (!plot.yLabel.empty())
    drawTextUpwards(image, st.pad,
                    centred((f.top + f.bottom) / 2, textWidth(plot.yLabel, st.text), image.height()),
                    plot.yLabel, st.text, kInk);
}

// A label cut to at most `maxWidth` pixels, ".." marking the cut.
std::string fitted(const std::string& label, int maxWidth, int scale) {
  if (textWidth(label, scale) <= maxWidth) return label;
  const int chars = (maxWidth / scale + 1) / kGlyphAdvance;
  return chars <= 2 ? std::string(std::max(chars, 0), '.') : label.substr(0, std::size_t(chars - 2)) + "..";
}

// In the top-right corner of the plot area. When the series outnumber the rows that fit, the last row says
// how many are left out.
void drawLegend(RgbImage& image, const LinePlot& plot, const Layout& layout) {
  const PlotFrame& f = layout.frame;
  const Style& st = layout.style;
  const int inset = 2 * st.gap, swatch = 4 * kGlyphAdvance * st.text, swatchGap = 2 * st.gap;
  const int rowHeight = textHeight(st.text) + 2 * st.gap;
  const int maxLabelWidth = (f.right - f.left) / 2;

  std::vector<std::string> labels;
  for (std::size_t i = 0; i < plot.series.size(); ++i) {
    const std::string& label = plot.series[i].label;
    labels.push_back(fitted(label.empty() ? "series " + std::to_string(i + 1) : label, maxLabelWidth, st.text));
  }
  const int rowsThatFit = std::max(1, (f.bottom - f.top - 2 * inset - 2 * st.gap) / rowHeight);
  std::size_t shown = labels.size();
  std::string more;
  if (int(labels.size()) > rowsThatFit) {
    shown = std::size_t(rowsThatFit - 1);
    more = "+" + std::to_string(labels.size() - shown) + " more";
  }
  int widest = textWidth(more, st.text) - swatch - swatchGap;
  for (std::size_t i = 0; i < shown; ++i) widest = std::max(widest, textWidth(labels[i], st.text));

  const int rows = int(shown) + (more.empty() ? 0 : 1);
  const int boxWidth = inset + swatch + swatchGap + widest + inset;
  const int boxHeight = 2 * inset + rows * rowHeight - 2 * st.gap;
  const int x0 = f.right - st.gap - boxWidth, y0 = f.top + st.gap;
  fillRect(image, x0, y0, x0 + boxWidth, y0 + boxHeight, kPaper);
  strokeRect(image, x0, y0, x0 + boxWidth, y0 + boxHeight, kMuted);
  const Clip everywhere{0, 0, image.width() - 1, image.height() - 1};
  for (std::size_t i = 0; i < shown; ++i) {
    const int top = y0 + inset + int(i) * rowHeight;
    const int middle = top + capHeight(st.text) / 2;
    drawLine(image, x0 + inset, middle, x0 + inset + swatch, middle, st.lineWidth, seriesColour(i), everywhere);
    drawText(image, x0 + inset + swatch + swatchGap, top, labels[i], st.text, kInk);
  }
  if (!more.empty()) drawText(image, x0 + inset, y0 + inset + int(shown) * rowHeight, more, st.text, kMuted);
}

int exponentOf(double positive) { return int(std::floor(std::log10(positive) + 1e-9)); }

std::string withoutTrailingZeros(const std::string& number) {
  const std::size_t e = number.find('e');
  std::string mantissa = number.substr(0, e);
  const std::string exponent = e == std::string::npos ? "" : number.substr(e);
  if (mantissa.find('.') != std::string::npos) {
    mantissa.erase(mantissa.find_last_not_of('0') + 1);
    if (mantissa.back() == '.') mantissa.pop_back();
  }
  return mantissa + exponent;
}

// Lossless for doubles in [-1e6, 1e6]: far enough outside any image, and inside int.
int toPixel(double position) {
  if (std::isnan(position)) return 0;
  return int(std::lround(std::clamp(position, -1e6, 1e6)));
}

}  // namespace

int PlotFrame::columnOf(double x) const { return toPixel(left + (x - xMin) / (xMax - xMin) * (right - left)); }
int PlotFrame::rowOf(double y) const { return toPixel(bottom - (y - yMin) / (yMax - yMin) * (bottom - top)); }

PlotFrame plotFrameFor(const LinePlot& plot, int width, int height) { return layoutFor(plot, width, height).frame; }

Rgb seriesColour(std::size_t index) {
  static constexpr Rgb kPalette[] = {{25, 100, 190},  {245, 130, 20}, {40, 150, 60},   {210, 40, 40},
                                     {140, 80, 180},  {140, 90, 60},  {220, 100, 180}, {120, 120, 120},
                                     {170, 170, 30},  {20, 170, 200}};
  constexpr std::size_t kPaletteSize = sizeof(kPalette) / sizeof(kPalette[0]);
  if (index < kPaletteSize) return kPalette[index];
  // Successive golden-angle hues never repeat and stay far from their neighbours; alternating saturation
  // separates the ones that land close after many turns.
  const double hue = std::fmod(double(index - kPaletteSize) * 137.50776405 + 15, 360) / 60;
  const double saturation = index % 2 ? 0.9 : 0.6, value = 0.8;
  const double chroma = value * saturation;
  const double second = chroma * (1 - std::fabs(std::fmod(hue, 2) - 1));
  double r = 0, g = 0, b = 0;
  switch (int(hue)) {
    case 0: r = chroma, g = second; break;
    case 1: r = second, g = chroma; break;
    case 2: g = chroma, b = second; break;
    case 3: g = second, b = chroma; break;
    case 4: r = second, b = chroma; break;
    default: r = chroma, b = second; break;
  }
  const double base = value - chroma;
  const auto byte = [&](double c) { return std::uint8_t(std::lround(255 * (c + base))); };
  return {byte(r), byte(g), byte(b)};
}

AxisTicks niceTicks(double lo, double hi, int target) {
  AxisTicks ticks;
  if (!(std::isfinite(lo) && std::isfinite(hi) && hi > lo) || target < 1) return ticks;
  const double raw = (hi - lo) / target;
  if (!std::isfinite(raw) || raw <= 0) return ticks;
  const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
  const double fraction = raw / magnitude;
  ticks.step = (fraction < 1.5 ? 1 : fraction < 3.5 ? 2 : fraction < 7.5 ? 5 : 10) * magnitude;
  // Tick k is k * step, not a running sum, so that rounding errors do not add up along the axis.
  const double first = std::ceil(lo / ticks.step - 1e-9), last = std::floor(hi / ticks.step + 1e-9);
  if (!(last - first < 1000)) return {};  // a step lost in rounding: no ticks rather than a million
  for (double k = first; k <= last; ++k) {
    const double value = k * ticks.step;
    ticks.values.push_back(std::fabs(value) < 1e-9 * ticks.step ? 0 : value);
  }
  return ticks;
}

std::vector<std::string> tickLabels(const AxisTicks& ticks) {
  double largest = 0;
  for (const double v : ticks.values) largest = std::max(largest, std::fabs(v));
  const bool scientific = largest >= 1e5 || (largest > 0 && largest < 1e-3);
  const int stepExponent = ticks.step > 0 ? exponentOf(ticks.step) : 0;
  std::vector<std::string> labels;
  for (const double v : ticks.values) {
    if (std::fabs(v) < 1e-6 * ticks.step) {
      labels.push_back("0");
      continue;
    }
    char text[64];
    if (scientific)
      std::snprintf(text, sizeof text, "%.*e", std::clamp(exponentOf(std::fabs(v)) - stepExponent, 0, 15), v);
    else
      std::snprintf(text, sizeof text, "%.*f", std::clamp(-stepExponent, 0, 15), v);
    labels.push_back(withoutTrailingZeros(text));
  }
  return labels;
}

RgbImage renderLinePlot(const LinePlot& plot, int width, int height) {
  const Layout layout = layoutFor(plot, width, height);
  const PlotFrame& f = layout.frame;
  RgbImage image(width, height, kPaper);
  drawGrid(image, layout);
  for (std::size_t i = 0; i < plot.series.size(); ++i) drawSeries(image, plot.series[i], seriesColour(i), layout);
  strokeRect(image, f.left, f.top, f.right, f.bottom, kInk);
  drawAxes(image, layout);
  drawTitleAndAxisLabels(image, plot, layout);
  if (!layout.hasData) {
    const int scale = layout.style.text;
    drawText(image, (f.left + f.right - textWidth("no data", scale)) / 2, (f.top + f.bottom - textHeight(scale)) / 2,
             "no data", scale, kMuted);
  }
  if (plot.series.size() > 1) drawLegend(image, plot, layout);
  return image;
}

void writeLinePlotPng(const std::string& path, const LinePlot& plot) { writePng(path, renderLinePlot(plot)); }

}  // namespace dpm
