#include "io/run_folder_lock.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <ctime>

#include <fmt/core.h>

#include "core/diagnostics.hpp"

namespace dpm {
namespace {

std::string readAll(int fd) {
  std::string text;
  char buffer[256];
  ::lseek(fd, 0, SEEK_SET);
  for (ssize_t n; (n = ::read(fd, buffer, sizeof buffer)) > 0;) text.append(buffer, static_cast<std::size_t>(n));
  while (!text.empty() && (text.back() == '\n' || text.back() == '\r')) text.pop_back();
  return text;
}

std::string nowUtc() {
  const std::time_t now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::tm utc{};
  gmtime_r(&now, &utc);
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%d %H:%M:%S UTC", &utc);
  return text;
}

}  // namespace

std::optional<RunFolderLock> RunFolderLock::tryAcquire(const std::filesystem::path& folder, std::string& holder) {
  const std::string path = (folder / kFileName).string();
  const int fd = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd < 0) throw RunError(fmt::format("cannot open the run folder's lock {}: {}", path, std::strerror(errno)));
  if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
    const int error = errno;
    holder = readAll(fd);
    ::close(fd);
    if (error == EWOULDBLOCK) {
      if (holder.empty()) holder = "another process";
      return std::nullopt;
    }
    throw RunError(fmt::format("cannot lock the run folder ({}): {}", path, std::strerror(error)));
  }
  // Who holds it, for the message a second run prints. Informative only: the flock is the lock.
  const std::string who = fmt::format("dpmapp pid {} since {}\n", ::getpid(), nowUtc());
  if (::ftruncate(fd, 0) == 0) {
    ::lseek(fd, 0, SEEK_SET);
    [[maybe_unused]] const ssize_t written = ::write(fd, who.data(), who.size());
  }
  return RunFolderLock(fd);
}

RunFolderLock::RunFolderLock(RunFolderLock&& other) noexcept : fd_(other.fd_) { other.fd_ = -1; }

RunFolderLock::~RunFolderLock() {
  if (fd_ < 0) return;
  // Emptied while still held: a folder a run has left is the same whichever process ran it.
  [[maybe_unused]] const int truncated = ::ftruncate(fd_, 0);
  ::close(fd_);  // releases the flock
}

}  // namespace dpm
