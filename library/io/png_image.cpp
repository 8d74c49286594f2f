#include "io/png_image.hpp"

#include <algorithm>
#include <array>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string_view>
#include <system_error>

#include "io/atomic_file.hpp"

namespace dpm {

RgbImage::RgbImage(int width, int height, Rgb background) : width_(width), height_(height) {
  if (width < 1 || height < 1)
    throw std::invalid_argument("image size " + std::to_string(width) + "x" + std::to_string(height) +
                                ": both sides must be at least 1 pixel");
  pixels_.resize(std::size_t(width) * std::size_t(height) * 3);
  for (std::size_t i = 0; i < pixels_.size(); i += 3) {
    pixels_[i] = background.r;
    pixels_[i + 1] = background.g;
    pixels_[i + 2] = background.b;
  }
}

Rgb RgbImage::at(int x, int y) const {
  if (!contains(x, y))
    throw std::out_of_range("pixel (" + std::to_string(x) + ", " + std::to_string(y) + ") is outside the " +
                            std::to_string(width_) + "x" + std::to_string(height_) + " image");
  const std::size_t i = (std::size_t(y) * std::size_t(width_) + std::size_t(x)) * 3;
  return {pixels_[i], pixels_[i + 1], pixels_[i + 2]};
}

void RgbImage::set(int x, int y, Rgb colour) {
  if (!contains(x, y)) return;
  const std::size_t i = (std::size_t(y) * std::size_t(width_) + std::size_t(x)) * 3;
  pixels_[i] = colour.r;
  pixels_[i + 1] = colour.g;
  pixels_[i + 2] = colour.b;
}

namespace {

// CRC-32 as PNG defines it (ISO 3309 polynomial, reflected, 0xEDB88320), one table lookup per byte.
const std::array<std::uint32_t, 256>& crcTable() {
  static const auto table = [] {
    std::array<std::uint32_t, 256> t{};
    for (std::uint32_t n = 0; n < 256; ++n) {
      std::uint32_t c = n;
      for (int k = 0; k < 8; ++k) c = (c & 1) ? 0xEDB88320u ^ (c >> 1) : c >> 1;
      t[n] = c;
    }
    return t;
  }();
  return table;
}

std::uint32_t crc32(std::string_view bytes) {
  const auto& table = crcTable();
  std::uint32_t c = 0xFFFFFFFFu;
  for (const char ch : bytes) c = table[(c ^ std::uint8_t(ch)) & 0xFF] ^ (c >> 8);
  return c ^ 0xFFFFFFFFu;
}

// The zlib stream's checksum of the uncompressed data (RFC 1950).
std::uint32_t adler32(const std::vector<std::uint8_t>& bytes) {
  constexpr std::uint32_t kModulus = 65521;
  std::uint32_t a = 1, b = 0;
  for (const std::uint8_t byte : bytes) {
    a = (a + byte) % kModulus;
    b = (b + a) % kModulus;
  }
  return (b << 16) | a;
}

void putBigEndian32(std::string& out, std::uint32_t v) {
  out.push_back(char(v >> 24));
  out.push_back(char(v >> 16));
  out.push_back(char(v >> 8));
  out.push_back(char(v));
}

// length, type, data, CRC of type and data.
void putChunk(std::string& out, std::string_view type, std::string_view data) {
  putBigEndian32(out, std::uint32_t(data.size()));
  const std::size_t typeStart = out.size();
  out.append(type);
  out.append(data);
  putBigEndian32(out, crc32(std::string_view(out).substr(typeStart)));
}

// PNG scanlines: a filter byte (0, none: the data is not compressed, so filtering would gain nothing)
// and the row's RGB bytes.
std::vector<std::uint8_t> scanlines(const RgbImage& image) {
  const std::size_t rowBytes = std::size_t(image.width()) * 3;
  std::vector<std::uint8_t> raw;
  raw.reserve((rowBytes + 1) * std::size_t(image.height()));
  for (int y = 0; y < image.height(); ++y) {
    raw.push_back(0);
    const auto row = image.bytes().begin() + std::ptrdiff_t(rowBytes * std::size_t(y));
    raw.insert(raw.end(), row, row + std::ptrdiff_t(rowBytes));
  }
  return raw;
}

// A zlib stream (RFC 1950) of stored deflate blocks (RFC 1951, BTYPE 00), each at most 65535 bytes, the
// largest a stored block's 16-bit length can say.
std::string storedZlibStream(const std::vector<std::uint8_t>& raw) {
  constexpr std::size_t kMaxStoredBlock = 65535;
  std::string out;
  out.reserve(raw.size() + raw.size() / kMaxStoredBlock * 5 + 16);
  // CMF 0x78: deflate with a 32 KiB window; FLG 0x01: no dictionary, "fastest" level, and the check bits
  // that make CMF*256 + FLG a multiple of 31.
  out.push_back(char(0x78));
  out.push_back(char(0x01));
  std::size_t done = 0;
  do {
    const std::size_t length = std::min(kMaxStoredBlock, raw.size() - done);
    const bool last = done + length == raw.size();
    out.push_back(char(last ? 1 : 0));  // BFINAL, BTYPE 00; the rest of the byte is padding
    out.push_back(char(length & 0xFF));  // LEN and NLEN, little-endian
    out.push_back(char(length >> 8));
    out.push_back(char(~length & 0xFF));
    out.push_back(char((~length >> 8) & 0xFF));
    out.append(reinterpret_cast<const char*>(raw.data() + done), length);
    done += length;
  } while (done < raw.size());
  putBigEndian32(out, adler32(raw));
  return out;
}

}  // namespace

std::string encodePng(const RgbImage& image) {
  std::string png("\x89PNG\r\n\x1a\n", 8);

  std::string header;
  putBigEndian32(header, std::uint32_t(image.width()));
  putBigEndian32(header, std::uint32_t(image.height()));
  header += char(8);  // bits per sample
  header += char(2);  // colour type: RGB
  header += char(0);  // compression: deflate (the only one)
  header += char(0);  // filter method: adaptive (the only one)
  header += char(0);  // no interlace
  putChunk(png, "IHDR", header);

  // The stream may span several IDAT chunks; splitting keeps each chunk well below PNG's 2^31 - 1 byte
  // limit, whatever the image size.
  constexpr std::size_t kMaxIdat = 1 << 20;
  const std::string stream = storedZlibStream(scanlines(image));
  for (std::size_t start = 0; start < stream.size(); start += kMaxIdat)
    putChunk(png, "IDAT", std::string_view(stream).substr(start, kMaxIdat));

  putChunk(png, "IEND", "");
  return png;
}

void writePng(const std::string& path, const RgbImage& image) { writeFileAtomically(path, encodePng(image)); }

}  // namespace dpm
