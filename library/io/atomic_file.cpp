#include "io/atomic_file.hpp"

#include <unistd.h>

#include <fstream>

#include "core/diagnostics.hpp"

namespace dpm {

std::filesystem::path temporaryPathFor(const std::filesystem::path& target) {
  return target.parent_path() / ("." + target.filename().string() + ".tmp" + std::to_string(::getpid()));
}

void commitFile(const std::filesystem::path& temporary, const std::filesystem::path& target) {
  std::error_code ec;
  std::filesystem::rename(temporary, target, ec);
  if (ec) throw RunError("cannot write '" + target.string() + "': " + ec.message());
}

void writeFileAtomically(const std::filesystem::path& target, const std::string& content) {
  const auto temporary = temporaryPathFor(target);
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    out << content;
    out.flush();
    if (!out) throw RunError("cannot write '" + temporary.string() + "' (disk full or no permission?)");
  }
  commitFile(temporary, target);
}

}  // namespace dpm
