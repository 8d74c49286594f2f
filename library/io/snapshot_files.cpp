#include "io/snapshot_files.hpp"

#include <cstdio>
#include <vector>

#include "core/diagnostics.hpp"

namespace dpm {
namespace {

// The number in "<prefix>_<digits>.<extension>", or -1 when `name` is not a file of this series.
long long numberOf(const std::string& name, const std::string& prefix, const std::string& extension) {
  const std::string head = prefix + "_", tail = "." + extension;
  if (name.size() <= head.size() + tail.size() || name.compare(0, head.size(), head) != 0 ||
      name.compare(name.size() - tail.size(), tail.size(), tail) != 0)
    return -1;
  const std::string digits = name.substr(head.size(), name.size() - head.size() - tail.size());
  if (digits.size() > 12 || digits.find_first_not_of("0123456789") != std::string::npos) return -1;
  return std::stoll(digits);
}

}  // namespace

std::string snapshotFileName(const std::string& prefix, std::size_t number, const std::string& extension) {
  char digits[32];
  std::snprintf(digits, sizeof digits, "%06zu", number);
  return prefix + "_" + digits + "." + extension;
}

std::size_t removeSnapshotsFrom(const std::filesystem::path& folder, const std::string& prefix,
                                const std::string& extension, std::size_t first) {
  std::vector<std::filesystem::path> stale;
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(folder, ec)) {
    std::string name = entry.path().filename().string();
    // Temporaries are ".<name>.tmp<pid>" (io/atomic_file.hpp): a write that was killed half way.
    const auto tmp = name.rfind(".tmp");
    const bool temporary = name.size() > 1 && name[0] == '.' && tmp != std::string::npos;
    if (temporary) name = name.substr(1, tmp - 1);
    const long long number = numberOf(name, prefix, extension);
    const bool staleSnapshot = number >= 0 && (temporary || static_cast<std::size_t>(number) >= first);
    const bool staleIndex = temporary && name == prefix + ".pvd";  // the restart rewrites the index itself
    if (staleSnapshot || staleIndex) stale.push_back(entry.path());
  }
  if (ec) throw RunError("cannot list '" + folder.string() + "' to continue the run: " + ec.message());
  for (const auto& file : stale) {
    std::filesystem::remove(file, ec);
    if (ec) throw RunError("cannot remove the stale snapshot '" + file.string() + "': " + ec.message());
  }
  return stale.size();
}

void requireSeriesFiles(const std::filesystem::path& series, const std::vector<PvdSeries::Entry>& entries) {
  const auto folder = series.parent_path();
  for (const auto& e : entries)
    if (!std::filesystem::exists(folder / e.dataset))
      throw RunError("cannot continue '" + series.string() + "': its snapshot '" + (folder / e.dataset).string() +
                     "' (t = " + std::to_string(e.time) + " s) is missing");
}

}  // namespace dpm
