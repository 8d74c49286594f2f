#include "io/file_checksum.hpp"

#include <cstdint>
#include <cstdio>
#include <fstream>
#include <vector>

#include "core/diagnostics.hpp"
#include "io/checkpoint_file.hpp"

namespace dpm {

std::string fileChecksum(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw RunError("cannot read '" + path.string() + "' to compute its checksum");
  // In pieces: a long run's snapshot file may be larger than the memory it is worth.
  std::uint64_t hash = kFnv1a64Basis;
  std::vector<char> buffer(1 << 16);
  while (in) {
    in.read(buffer.data(), static_cast<std::streamsize>(buffer.size()));
    hash = fnv1a64(std::string_view(buffer.data(), static_cast<std::size_t>(in.gcount())), hash);
  }
  if (in.bad()) throw RunError("cannot read '" + path.string() + "' to compute its checksum");
  char text[32];
  std::snprintf(text, sizeof text, "fnv1a64:%016llx", static_cast<unsigned long long>(hash));
  return text;
}

}  // namespace dpm
