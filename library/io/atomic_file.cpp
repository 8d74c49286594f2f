#include "io/atomic_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include <fstream>

#include "core/diagnostics.hpp"

namespace dpm {

std::filesystem::path temporaryPathFor(const std::filesystem::path& target) {
  std::string name = ".";
  name += target.filename().string();  // appended, not concatenated: GCC 12's -Wrestrict misfires on '+' here
  name += ".tmp" + std::to_string(::getpid());
  return target.parent_path() / name;
}

void commitFile(const std::filesystem::path& temporary, const std::filesystem::path& target) {
  std::error_code ec;
  std::filesystem::rename(temporary, target, ec);
  if (ec) {
    std::error_code ignored;  // a failed write leaves nothing behind
    std::filesystem::remove(temporary, ignored);
    throw RunError("cannot write '" + target.string() + "': " + ec.message());
  }
}

void writeFileAtomically(const std::filesystem::path& target, const std::string& content) {
  const auto temporary = temporaryPathFor(target);
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    out << content;
    out.flush();
    if (!out) {
      std::error_code ignored;
      std::filesystem::remove(temporary, ignored);
      throw RunError("cannot write '" + target.string() + "' (through '" + temporary.filename().string() +
                     "': disk full, no permission or no such folder?)");
    }
  }
  commitFile(temporary, target);
}

void writeFileDurably(const std::filesystem::path& target, const std::string& content) {
  const auto temporary = temporaryPathFor(target);
  const int fd = ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) throw RunError("cannot write '" + temporary.string() + "': " + std::strerror(errno));
  std::size_t done = 0;
  while (done < content.size()) {
    const ssize_t n = ::write(fd, content.data() + done, content.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const std::string why = std::strerror(errno);
      ::close(fd);
      std::filesystem::remove(temporary);
      throw RunError("cannot write '" + temporary.string() + "': " + why + " (disk full?)");
    }
    done += static_cast<std::size_t>(n);
  }
  const bool synced = ::fsync(fd) == 0;
  ::close(fd);
  if (!synced) throw RunError("cannot flush '" + temporary.string() + "' to disk: " + std::strerror(errno));
  commitFile(temporary, target);
  const int folder = ::open(target.parent_path().empty() ? "." : target.parent_path().c_str(), O_RDONLY | O_DIRECTORY);
  if (folder >= 0) {
    ::fsync(folder);  // the rename itself; best effort (some file systems refuse it)
    ::close(folder);
  }
}

}  // namespace dpm
