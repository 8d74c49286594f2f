// The PNG writer and the line plots (library/io/png_image, line_plot, bitmap_font). The PNG files are read
// back by a decoder written here, independently of the writer (bitwise CRC-32 rather than a table): it checks
// the signature, every chunk's CRC, the IHDR fields, the stored deflate blocks, the Adler-32 and the pixel
// count, so that a file these tests accept is one any PNG reader accepts. The plots are checked at the pixels
// where their data must be drawn, which PlotFrame gives.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "../scratch_folder.hpp"
#include "io/bitmap_font.hpp"
#include "io/line_plot.hpp"
#include "io/png_image.hpp"

using namespace dpm;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

// ---- A decoder for PNGs whose zlib stream holds only stored blocks ---------------------------------------

std::uint32_t bitwiseCrc32(const std::string& bytes) {
  std::uint32_t crc = 0xFFFFFFFFu;
  for (const char c : bytes) {
    crc ^= std::uint8_t(c);
    for (int bit = 0; bit < 8; ++bit) crc = (crc >> 1) ^ (0xEDB88320u & (0u - (crc & 1u)));
  }
  return ~crc;
}

std::uint32_t adler32Of(const std::vector<std::uint8_t>& bytes) {
  std::uint32_t a = 1, b = 0;
  for (const std::uint8_t byte : bytes) {
    a = (a + byte) % 65521;
    b = (b + a) % 65521;
  }
  return (b << 16) | a;
}

std::uint32_t bigEndian32(const std::string& bytes, std::size_t at) {
  if (at + 4 > bytes.size()) throw std::runtime_error("truncated at byte " + std::to_string(at));
  return std::uint32_t(std::uint8_t(bytes[at])) << 24 | std::uint32_t(std::uint8_t(bytes[at + 1])) << 16 |
         std::uint32_t(std::uint8_t(bytes[at + 2])) << 8 | std::uint32_t(std::uint8_t(bytes[at + 3]));
}

struct DecodedPng {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgb;         // the pixels, without the filter bytes
  std::vector<std::size_t> blockSizes;   // of the stored deflate blocks, in order
  int idatChunks = 0;

  Rgb at(int x, int y) const {
    const std::size_t i = (std::size_t(y) * std::size_t(width) + std::size_t(x)) * 3;
    return {rgb[i], rgb[i + 1], rgb[i + 2]};
  }
};

// Throws std::runtime_error saying what is wrong with the file.
DecodedPng decodeStoredPng(const std::string& png) {
  const auto fail = [](const std::string& why) { throw std::runtime_error(why); };
  if (png.compare(0, 8, std::string("\x89PNG\r\n\x1a\n", 8)) != 0) fail("bad signature");

  DecodedPng decoded;
  std::string stream;  // the IDAT chunks' data, joined
  std::vector<std::string> chunkTypes;
  std::size_t at = 8;
  while (at < png.size()) {
    const std::uint32_t length = bigEndian32(png, at);
    if (at + 12 + length > png.size()) fail("chunk at byte " + std::to_string(at) + " runs past the end");
    const std::string type = png.substr(at + 4, 4), data = png.substr(at + 8, length);
    if (bigEndian32(png, at + 8 + length) != bitwiseCrc32(type + data)) fail("bad CRC in chunk " + type);
    chunkTypes.push_back(type);
    if (type == "IHDR") {
      if (length != 13) fail("IHDR is " + std::to_string(length) + " bytes");
      decoded.width = int(bigEndian32(data, 0));
      decoded.height = int(bigEndian32(data, 4));
      if (data[8] != 8 || data[9] != 2 || data[10] != 0 || data[11] != 0 || data[12] != 0)
        fail("IHDR is not 8-bit RGB, deflate, adaptive filtering, no interlace");
    } else if (type == "IDAT") {
      stream += data;
      ++decoded.idatChunks;
    } else if (type == "IEND") {
      if (length != 0) fail("IEND is not empty");
    }
    at += 12 + length;
  }
  if (chunkTypes.empty() || chunkTypes.front() != "IHDR") fail("IHDR is not the first chunk");
  if (chunkTypes.back() != "IEND") fail("IEND is not the last chunk");
  if (decoded.width < 1 || decoded.height < 1) fail("empty image");

  // zlib header, then stored blocks until the final one, then the Adler-32 of what they hold.
  if (stream.size() < 6) fail("zlib stream too short");
  const int cmf = std::uint8_t(stream[0]), flg = std::uint8_t(stream[1]);
  if ((cmf & 0x0F) != 8 || (cmf * 256 + flg) % 31 != 0 || (flg & 0x20)) fail("bad zlib header");
  std::vector<std::uint8_t> raw;
  std::size_t p = 2;
  for (bool last = false; !last;) {
    if (p + 5 > stream.size()) fail("deflate block header runs past the end");
    const int header = std::uint8_t(stream[p]);
    last = header & 1;
    if ((header >> 1 & 3) != 0) fail("a deflate block that is not stored");
    const std::size_t len = std::uint8_t(stream[p + 1]) | std::size_t(std::uint8_t(stream[p + 2])) << 8;
    const std::size_t nlen = std::uint8_t(stream[p + 3]) | std::size_t(std::uint8_t(stream[p + 4])) << 8;
    if ((len ^ 0xFFFF) != nlen) fail("LEN and NLEN disagree");
    p += 5;
    if (p + len > stream.size()) fail("stored block runs past the end");
    raw.insert(raw.end(), stream.begin() + std::ptrdiff_t(p), stream.begin() + std::ptrdiff_t(p + len));
    decoded.blockSizes.push_back(len);
    p += len;
  }
  if (p + 4 != stream.size()) fail("the zlib stream does not end with its Adler-32");
  if (bigEndian32(stream, p) != adler32Of(raw)) fail("bad Adler-32");

  const std::size_t rowBytes = std::size_t(decoded.width) * 3 + 1;
  if (raw.size() != rowBytes * std::size_t(decoded.height))
    fail("decoded " + std::to_string(raw.size()) + " bytes for " + std::to_string(decoded.height) + " rows of " +
         std::to_string(rowBytes));
  for (int y = 0; y < decoded.height; ++y) {
    const auto row = raw.begin() + std::ptrdiff_t(rowBytes * std::size_t(y));
    if (*row != 0) fail("row " + std::to_string(y) + " has filter type " + std::to_string(int(*row)));
    decoded.rgb.insert(decoded.rgb.end(), row + 1, row + std::ptrdiff_t(rowBytes));
  }
  return decoded;
}

std::string readFile(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::vector<std::string> filesIn(const std::filesystem::path& folder) {
  std::vector<std::string> names;
  for (const auto& entry : std::filesystem::directory_iterator(folder))
    names.push_back(entry.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

std::string describe(Rgb c) {
  std::ostringstream out;
  out << "rgb(" << int(c.r) << ", " << int(c.g) << ", " << int(c.b) << ")";
  return out.str();
}

// x in [0, 1] at `n` points, y = value everywhere.
LineSeries horizontalLine(const std::string& label, double value, int n = 11) {
  LineSeries s{label, {}, {}};
  for (int i = 0; i < n; ++i) {
    s.x.push_back(double(i) / (n - 1));
    s.y.push_back(value);
  }
  return s;
}

bool imageContains(const RgbImage& image, Rgb colour) {
  for (int y = 0; y < image.height(); ++y)
    for (int x = 0; x < image.width(); ++x)
      if (image.at(x, y) == colour) return true;
  return false;
}

}  // namespace

// ---- The decoder itself, against published check values -------------------------------------------------

TEST(PngTestDecoder, ChecksumsMatchTheirPublishedCheckValues) {
  EXPECT_EQ(bitwiseCrc32("123456789"), 0xCBF43926u);  // the CRC-32 check value (ISO 3309 / ITU-T V.42)
  const std::string wikipedia = "Wikipedia";            // the worked example of Adler-32's definition
  EXPECT_EQ(adler32Of(std::vector<std::uint8_t>(wikipedia.begin(), wikipedia.end())), 0x11E60398u);
}

// ---- RgbImage and the PNG encoding -----------------------------------------------------------------------

TEST(RgbImage, RefusesEmptySizesAndClipsDrawingAtItsBorder) {
  EXPECT_THROW(RgbImage(0, 5), std::invalid_argument);
  EXPECT_THROW(RgbImage(5, -1), std::invalid_argument);
  RgbImage image(3, 2, {1, 2, 3});
  EXPECT_EQ(image.at(2, 1), (Rgb{1, 2, 3}));
  image.set(-1, 0, {9, 9, 9});  // ignored, not a crash
  image.set(3, 1, {9, 9, 9});
  image.set(1, 1, {7, 8, 9});
  EXPECT_EQ(image.at(1, 1), (Rgb{7, 8, 9}));
  EXPECT_THROW(image.at(3, 0), std::out_of_range);
  EXPECT_EQ(image.bytes().size(), 3u * 2u * 3u);
}

TEST(PngEncoding, DecodesBackToTheSamePixels) {
  // 300 x 250 x 3 bytes need several stored blocks; every pixel differs from its neighbours.
  RgbImage image(300, 250);
  for (int y = 0; y < image.height(); ++y)
    for (int x = 0; x < image.width(); ++x)
      image.set(x, y, {std::uint8_t(x), std::uint8_t(y), std::uint8_t(x * 7 + y * 13)});
  const DecodedPng decoded = decodeStoredPng(encodePng(image));
  EXPECT_EQ(decoded.width, 300);
  EXPECT_EQ(decoded.height, 250);
  EXPECT_EQ(decoded.rgb, image.bytes());
  EXPECT_GT(decoded.blockSizes.size(), 1u);
  for (const std::size_t size : decoded.blockSizes) EXPECT_LE(size, 65535u);
}

TEST(PngEncoding, SinglePixelImage) {
  const DecodedPng decoded = decodeStoredPng(encodePng(RgbImage(1, 1, {10, 20, 30})));
  EXPECT_EQ(decoded.width, 1);
  EXPECT_EQ(decoded.height, 1);
  EXPECT_EQ(decoded.at(0, 0), (Rgb{10, 20, 30}));
  EXPECT_EQ(decoded.blockSizes, std::vector<std::size_t>{4});  // the filter byte and one pixel
}

TEST(PngEncoding, AFullStoredBlockIsNotFollowedByAnEmptyOne) {
  // 15 rows of 1456 pixels are 15 * (3 * 1456 + 1) = 65535 bytes: exactly one full stored block.
  EXPECT_EQ(decodeStoredPng(encodePng(RgbImage(1456, 15))).blockSizes, std::vector<std::size_t>{65535});
  EXPECT_EQ(decodeStoredPng(encodePng(RgbImage(1456, 16))).blockSizes, (std::vector<std::size_t>{65535, 4369}));
}

TEST(PngEncoding, ALargeImageSpansSeveralIdatChunks) {
  const RgbImage image(1000, 400, {3, 2, 1});  // 1.2 MB of scanlines
  const DecodedPng decoded = decodeStoredPng(encodePng(image));
  EXPECT_GT(decoded.idatChunks, 1);
  EXPECT_EQ(decoded.rgb, image.bytes());
}

// ---- Writing files ---------------------------------------------------------------------------------------

TEST(WritePng, WritesTheFileAndLeavesNoTemporaryBehind) {
  const test::ScratchFolder scratch("png_write");
  const std::string path = (scratch.path() / "plot.png").string();
  RgbImage image(4, 3, {0, 128, 255});
  writePng(path, image);
  EXPECT_EQ(filesIn(scratch.path()), std::vector<std::string>{"plot.png"});
  EXPECT_EQ(decodeStoredPng(readFile(path)).rgb, image.bytes());

  // Overwriting an existing file replaces it whole.
  image.set(0, 0, {1, 1, 1});
  writePng(path, image);
  EXPECT_EQ(decodeStoredPng(readFile(path)).at(0, 0), (Rgb{1, 1, 1}));
  EXPECT_EQ(filesIn(scratch.path()), std::vector<std::string>{"plot.png"});
}

TEST(WritePng, AMissingOrUnwritableFolderThrowsWithThePath) {
  const test::ScratchFolder scratch("png_unwritable");
  const auto expectThrowsNaming = [](const std::string& path) {
    try {
      writePng(path, RgbImage(2, 2));
      ADD_FAILURE() << "writing " << path << " did not throw";
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
    }
  };
  expectThrowsNaming((scratch.path() / "missing" / "plot.png").string());
  { std::ofstream(scratch.path() / "a_file") << "not a folder"; }
  expectThrowsNaming((scratch.path() / "a_file" / "plot.png").string());
  // The temporary is written, but cannot be renamed over a folder: it must not stay behind.
  std::filesystem::create_directory(scratch.path() / "a_folder.png");
  expectThrowsNaming((scratch.path() / "a_folder.png").string());
  EXPECT_EQ(filesIn(scratch.path()), (std::vector<std::string>{"a_file", "a_folder.png"}));
}

TEST(WritePng, AReadOnlyFolderThrowsWithThePath) {
  // /proc takes no new files, for root too (a folder without write permission would not stop root, as in CI).
  const std::string path = "/proc/dpm_test_plot.png";
  bool threw = false;
  try {
    writePng(path, RgbImage(2, 2));
  } catch (const std::runtime_error& e) {
    threw = true;
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
  EXPECT_TRUE(threw);
  EXPECT_FALSE(std::filesystem::exists(path));
}

// ---- Line plots ------------------------------------------------------------------------------------------

TEST(LinePlot, AHorizontalLineIsDrawnInItsColourAlongItsRow) {
  const test::ScratchFolder scratch("line_plot_row");
  LinePlot plot{"y = 1", "x (m)", "y (kg/m^3)", {horizontalLine("one", 1)}};
  const std::string path = (scratch.path() / "line.png").string();
  writeLinePlotPng(path, plot);
  const DecodedPng png = decodeStoredPng(readFile(path));
  ASSERT_EQ(png.width, 800);
  ASSERT_EQ(png.height, 500);

  const PlotFrame frame = plotFrameFor(plot);
  ASSERT_LT(frame.yMin, 1);
  ASSERT_GT(frame.yMax, 1);
  const int row = frame.rowOf(1);
  EXPECT_GT(row, frame.top);
  EXPECT_LT(row, frame.bottom);
  for (int column = frame.columnOf(0); column <= frame.columnOf(1); ++column)
    ASSERT_EQ(png.at(column, row), seriesColour(0)) << "column " << column << ": " << describe(png.at(column, row));
  // Nowhere else: not left of the first point, nor well above or below the line.
  EXPECT_NE(png.at(frame.columnOf(0) - 3, row), seriesColour(0));
  EXPECT_NE(png.at(frame.columnOf(0.5), row - 5), seriesColour(0));
  EXPECT_NE(png.at(frame.columnOf(0.5), row + 5), seriesColour(0));
  // The file holds what renderLinePlot draws.
  EXPECT_EQ(png.rgb, renderLinePlot(plot).bytes());
}

TEST(LinePlot, NaNAndInfinitePointsBreakTheLine) {
  LineSeries s = horizontalLine("gappy", 2, 101);
  s.y[20] = -kInf;  // x = 0.2
  s.y[50] = kNaN;   // x = 0.5
  s.x[65] = kNaN;   // x = 0.65
  s.x[80] = kInf;   // x = 0.8
  const LinePlot plot{"", "", "", {s}};
  const RgbImage image = renderLinePlot(plot);
  const PlotFrame frame = plotFrameFor(plot);
  // The skipped points do not stretch the range.
  EXPECT_TRUE(std::isfinite(frame.xMin) && std::isfinite(frame.xMax) && std::isfinite(frame.yMin) &&
              std::isfinite(frame.yMax));
  EXPECT_LT(frame.xMax, 1.1);
  const int row = frame.rowOf(2);
  const Rgb colour = seriesColour(0);
  EXPECT_EQ(image.at(frame.columnOf(0.3), row), colour);
  EXPECT_EQ(image.at(frame.columnOf(0.49), row), colour);
  EXPECT_EQ(image.at(frame.columnOf(0.51), row), colour);
  EXPECT_EQ(image.at(frame.columnOf(0.9), row), colour);
  for (const double gapCentre : {0.2, 0.5, 0.65, 0.8}) {
    const int column = frame.columnOf(gapCentre);
    EXPECT_NE(image.at(column, row), colour) << "at x = " << gapCentre;
  }
}

TEST(LinePlot, APointBetweenGapsIsADot) {
  const LineSeries s{"lonely", {0, 0.5, 1}, {kNaN, 3, kNaN}};
  const LinePlot plot{"", "", "", {s}};
  const RgbImage image = renderLinePlot(plot);
  const PlotFrame frame = plotFrameFor(plot);
  EXPECT_EQ(image.at(frame.columnOf(0.5), frame.rowOf(3)), seriesColour(0));
}

TEST(LinePlot, ConstantSeriesGetAPaddedRange) {
  for (const double value : {0.0, 1.0, -3.0, 1e-12, 1e12}) {
    const LinePlot plot{"constant", "x", "y", {horizontalLine("c", value)}};
    const PlotFrame frame = plotFrameFor(plot);
    EXPECT_LT(frame.yMin, value) << value;
    EXPECT_GT(frame.yMax, value) << value;
    EXPECT_TRUE(std::isfinite(frame.yMin) && std::isfinite(frame.yMax)) << value;
    const RgbImage image = renderLinePlot(plot);
    EXPECT_EQ(image.at(frame.columnOf(0.5), frame.rowOf(value)), seriesColour(0)) << value;
  }
  // A single point: constant in x as well.
  const LinePlot point{"", "", "", {LineSeries{"p", {4}, {5}}}};
  const PlotFrame frame = plotFrameFor(point);
  EXPECT_LT(frame.xMin, 4);
  EXPECT_GT(frame.xMax, 4);
  EXPECT_EQ(renderLinePlot(point).at(frame.columnOf(4), frame.rowOf(5)), seriesColour(0));
}

TEST(LinePlot, ManySeriesEachGetTheirOwnColour) {
  constexpr int kSeries = 25;
  LinePlot plot{"many", "x", "y", {}};
  for (int i = 0; i < kSeries; ++i) plot.series.push_back(horizontalLine("series number " + std::to_string(i), i));
  std::set<std::tuple<int, int, int>> colours;
  for (int i = 0; i < kSeries; ++i) {
    const Rgb c = seriesColour(std::size_t(i));
    colours.insert({c.r, c.g, c.b});
    EXPECT_NE(c, (Rgb{255, 255, 255}));
  }
  EXPECT_EQ(colours.size(), std::size_t(kSeries));

  const RgbImage image = renderLinePlot(plot);
  const PlotFrame frame = plotFrameFor(plot);
  // The legend sits top right: at the left end every line shows, each in its colour.
  for (int i = 0; i < kSeries; ++i)
    EXPECT_EQ(image.at(frame.columnOf(0.05), frame.rowOf(i)), seriesColour(std::size_t(i))) << "series " << i;
  // Far more series than legend rows: still a plot, not an exception.
  for (int i = kSeries; i < 300; ++i) plot.series.push_back(horizontalLine("", i));
  EXPECT_NO_THROW(renderLinePlot(plot));
}

TEST(LinePlot, NoSeriesOrNoFinitePointsStillMakeAPlot) {
  const LinePlot empty{"nothing yet", "z (m)", "density (kg/m^3)", {}};
  const PlotFrame frame = plotFrameFor(empty);
  EXPECT_LT(frame.xMin, frame.xMax);
  EXPECT_LT(frame.yMin, frame.yMax);
  const RgbImage image = renderLinePlot(empty);
  EXPECT_FALSE(imageContains(image, seriesColour(0)));
  EXPECT_TRUE(imageContains(image, Rgb{0, 0, 0}));  // the frame and its labels

  const LinePlot allNaN{"", "", "", {LineSeries{"a", {kNaN, 1}, {0, kNaN}}, LineSeries{"b", {}, {}}}};
  EXPECT_NO_THROW(renderLinePlot(allNaN));
  EXPECT_TRUE(std::isfinite(plotFrameFor(allNaN).xMax));
}

TEST(LinePlot, MismatchedLengthsAndTinyImagesAreRefused) {
  const LinePlot bad{"", "", "", {LineSeries{"bad", {1, 2, 3}, {1, 2}}}};
  EXPECT_THROW(renderLinePlot(bad), std::invalid_argument);
  const LinePlot good{"", "", "", {horizontalLine("ok", 1)}};
  EXPECT_THROW(renderLinePlot(good, 30, 20), std::invalid_argument);
  EXPECT_NO_THROW(renderLinePlot(good, 200, 120));
  EXPECT_NO_THROW(renderLinePlot(good, 2000, 1200));
}

// ---- Ticks -----------------------------------------------------------------------------------------------

TEST(AxisTicks, StepsAreOneTwoOrFiveTimesAPowerOfTen) {
  for (const auto& [lo, hi] : std::vector<std::pair<double, double>>{
           {0, 1}, {-0.04, 1.04}, {0, 0.013}, {1e-5, 2.3e-5}, {-7, 3}, {990, 1010}, {0, 3e7}, {-1e-9, 1e-9}}) {
    for (int target = 2; target <= 10; ++target) {
      const AxisTicks ticks = niceTicks(lo, hi, target);
      ASSERT_GT(ticks.step, 0) << lo << " " << hi;
      const double mantissa = ticks.step / std::pow(10.0, std::floor(std::log10(ticks.step) + 1e-9));
      EXPECT_TRUE(std::fabs(mantissa - 1) < 1e-9 || std::fabs(mantissa - 2) < 1e-9 || std::fabs(mantissa - 5) < 1e-9)
          << "step " << ticks.step << " for [" << lo << ", " << hi << "]";
      ASSERT_FALSE(ticks.values.empty());
      EXPECT_GE(ticks.values.front(), lo - 1e-9 * ticks.step);
      EXPECT_LE(ticks.values.back(), hi + 1e-9 * ticks.step);
      EXPECT_LE(int(ticks.values.size()), 2 * target + 2);
    }
  }
  EXPECT_TRUE(niceTicks(1, 1, 5).values.empty());
  EXPECT_TRUE(niceTicks(0, kInf, 5).values.empty());
  EXPECT_TRUE(niceTicks(kNaN, 1, 5).values.empty());
}

TEST(AxisTicks, LabelsAreShort) {
  EXPECT_EQ(tickLabels(niceTicks(0, 0.01, 5)),
            (std::vector<std::string>{"0", "0.002", "0.004", "0.006", "0.008", "0.01"}));
  EXPECT_EQ(tickLabels(niceTicks(1e-5, 2e-5, 2)), (std::vector<std::string>{"1e-05", "1.5e-05", "2e-05"}));
  EXPECT_EQ(tickLabels(niceTicks(-3, 3, 6)), (std::vector<std::string>{"-3", "-2", "-1", "0", "1", "2", "3"}));
  EXPECT_EQ(tickLabels(niceTicks(0, 2.5, 5)), (std::vector<std::string>{"0", "0.5", "1", "1.5", "2", "2.5"}));
  EXPECT_EQ(tickLabels(niceTicks(0, 2e6, 2)), (std::vector<std::string>{"0", "1e+06", "2e+06"}));
  EXPECT_EQ(tickLabels(niceTicks(0.3, 0.9, 3)), (std::vector<std::string>{"0.4", "0.6", "0.8"}));  // not 0.6000000001
}

// ---- The font --------------------------------------------------------------------------------------------

TEST(BitmapFont, EveryPrintableCharacterHasItsOwnGlyph) {
  std::set<GlyphRows> seen;
  for (int c = 33; c < 127; ++c) {
    const GlyphRows& rows = glyphFor(char(c));
    EXPECT_TRUE(std::any_of(rows.begin(), rows.end(), [](std::uint8_t r) { return r != 0; })) << char(c);
    for (const std::uint8_t r : rows) EXPECT_LT(r, 1 << kGlyphWidth) << char(c);
    EXPECT_TRUE(seen.insert(rows).second) << char(c) << " looks like another character";
  }
  const GlyphRows& space = glyphFor(' ');
  EXPECT_TRUE(std::all_of(space.begin(), space.end(), [](std::uint8_t r) { return r == 0; }));
}

TEST(BitmapFont, NonAsciiBytesAreQuestionMarksAndUnitsAreNot) {
  for (const char c : std::string("\xc2\xb3\t\n\x7f\x80\xff")) EXPECT_EQ(glyphFor(c), glyphFor('?')) << int(c);
  for (const char c : std::string("kg/m^3 1/s")) {
    if (c != ' ') {
      EXPECT_NE(glyphFor(c), glyphFor('?')) << c;
    }
  }
  EXPECT_EQ(textWidth("kg/m^3", 2), (6 * kGlyphAdvance - 1) * 2);
  EXPECT_EQ(textWidth("", 3), 0);
}

TEST(BitmapFont, TextStaysInItsBoxUprightAndTurned) {
  const std::string text = "kg/m^3 |Wy";
  for (const int scale : {1, 3}) {
    RgbImage upright(200, 100), turned(100, 200);
    drawText(upright, 10, 20, text, scale, {0, 0, 0});
    drawTextUpwards(turned, 20, 10, text, scale, {0, 0, 0});
    const auto inkBox = [](const RgbImage& image) {
      int x0 = image.width(), y0 = image.height(), x1 = -1, y1 = -1;
      for (int y = 0; y < image.height(); ++y)
        for (int x = 0; x < image.width(); ++x)
          if (image.at(x, y) == Rgb{0, 0, 0}) {
            x0 = std::min(x0, x), y0 = std::min(y0, y), x1 = std::max(x1, x), y1 = std::max(y1, y);
          }
      return std::array<int, 4>{x0, y0, x1, y1};
    };
    // '|' spans all 7 rows above the baseline, 'y' reaches the descender row, 'k' and '3' the sides.
    const int w = textWidth(text, scale), h = textHeight(scale);
    EXPECT_EQ(inkBox(upright), (std::array<int, 4>{10, 20, 10 + w - 1, 20 + h - 1})) << "scale " << scale;
    EXPECT_EQ(inkBox(turned), (std::array<int, 4>{20, 10, 20 + h - 1, 10 + w - 1})) << "scale " << scale;
    // Upwards: the first character is at the bottom, its top facing left. 'k' is a column of ink on its
    // left side, which turned lies along the bottom of the box.
    for (int row = 0; row < kCapHeight * scale; ++row)
      EXPECT_EQ(turned.at(20 + row, 10 + w - 1), (Rgb{0, 0, 0})) << "scale " << scale << " row " << row;
  }
}
