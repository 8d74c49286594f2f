#pragma once
// An 8-bit RGB raster and a PNG writer that needs no zlib: the pixel data goes into the zlib stream as
// *stored* (uncompressed) deflate blocks, which every PNG reader accepts. The files are larger than
// compressed ones (an 800x500 plot is about 1.2 MB), which is fine for the few plots a run writes and keeps
// the writer to a page of code with nothing to link.
#include <cstdint>
#include <string>
#include <vector>

namespace dpm {

struct Rgb {
  std::uint8_t r = 0, g = 0, b = 0;
  friend bool operator==(const Rgb&, const Rgb&) = default;
};

class RgbImage {
 public:
  // Throws std::invalid_argument unless both sizes are at least 1 (PNG has no empty images).
  RgbImage(int width, int height, Rgb background = {255, 255, 255});

  int width() const { return width_; }
  int height() const { return height_; }
  bool contains(int x, int y) const { return x >= 0 && y >= 0 && x < width_ && y < height_; }
  // (0, 0) is the top-left pixel. at() throws std::out_of_range outside the image; set() ignores such
  // pixels, so that drawing code clips at the border for free.
  Rgb at(int x, int y) const;
  void set(int x, int y, Rgb colour);
  // Row-major, 3 bytes a pixel, top row first: what a PNG scanline holds, without its filter byte.
  const std::vector<std::uint8_t>& bytes() const { return pixels_; }

 private:
  int width_, height_;
  std::vector<std::uint8_t> pixels_;
};

// The whole PNG file, in memory.
std::string encodePng(const RgbImage& image);
// Writes encodePng(image) through a temporary renamed to `path` (io/atomic_file.hpp), so that a reader never
// sees half a file. Throws RunError (a std::runtime_error) naming the path if it cannot be written.
void writePng(const std::string& path, const RgbImage& image);

}  // namespace dpm
