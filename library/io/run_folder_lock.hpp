#pragma once
// One run per folder at a time. Two processes continuing the same run would both append to its series
// and overwrite each other's checkpoints. A run, a resume or a restart holds an advisory lock on
// <folder>/.dpmapp.lock (flock) for as long as it runs. The kernel releases it when the process ends, however
// it ends, so a lock left by a killed run never blocks a later resume. The file itself stays: deleting it
// would let a third process lock a fresh file while a second still holds the old one. It names the holder
// while held and is empty after a run that ended normally.
#include <filesystem>
#include <optional>
#include <string>

namespace dpm {

class RunFolderLock {
 public:
  // Takes the lock, or returns nothing and says in `holder` who has it ("pid 123 since 2026-12-15 10:00:00 UTC").
  static std::optional<RunFolderLock> tryAcquire(const std::filesystem::path& folder, std::string& holder);
  RunFolderLock(RunFolderLock&& other) noexcept;
  RunFolderLock& operator=(RunFolderLock&&) = delete;
  RunFolderLock(const RunFolderLock&) = delete;
  ~RunFolderLock();

  static constexpr const char* kFileName = ".dpmapp.lock";

 private:
  explicit RunFolderLock(int fd) : fd_(fd) {}
  int fd_ = -1;
};

}  // namespace dpm
