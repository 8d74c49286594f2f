#pragma once
// Files are written under a temporary name in the same folder and renamed into place, so that a
// crash or a kill never leaves a half-written file under the real name.
#include <filesystem>
#include <string>

namespace dpm {

std::filesystem::path temporaryPathFor(const std::filesystem::path& target);
// Renames `temporary` to `target` (atomic on POSIX file systems); throws RunError on failure.
void commitFile(const std::filesystem::path& temporary, const std::filesystem::path& target);
void writeFileAtomically(const std::filesystem::path& target, const std::string& content);
// The same, and on disk before it is renamed (fsync of the file and of the folder): for checkpoints, which
// must survive a power cut as well as a kill.
void writeFileDurably(const std::filesystem::path& target, const std::string& content);

}  // namespace dpm
