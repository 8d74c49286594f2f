#pragma once
// A temporary folder owned by one test. ctest runs every TEST as its own process, in parallel under -j, so
// a fixed name would be shared by tests running at the same time: mkdtemp makes the name unique, and the
// destructor removes the folder. DPM_KEEP_TEST_FILES=1 keeps it for debugging (its path goes to stderr).
// Declare it before a RunPlan whose outputs write into it: the plan then closes its files first.
#include <stdlib.h>

#include <cerrno>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <string>
#include <system_error>

namespace dpm::test {

class ScratchFolder {
 public:
  // Creates <temporary folder>/dpm_test_<name>_XXXXXX (the temporary folder honours TMPDIR).
  explicit ScratchFolder(const std::string& name) {
    std::string pattern = (std::filesystem::temp_directory_path() / ("dpm_test_" + name + "_XXXXXX")).string();
    if (::mkdtemp(pattern.data()) == nullptr)
      throw std::filesystem::filesystem_error("cannot create a scratch folder", pattern,
                                              std::error_code(errno, std::generic_category()));
    path_ = pattern;
  }
  ~ScratchFolder() {
    if (keep()) {
      std::cerr << "DPM_KEEP_TEST_FILES: kept " << path_.string() << '\n';
      return;
    }
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
    if (ec) std::cerr << "cannot remove scratch folder " << path_.string() << ": " << ec.message() << '\n';
  }
  ScratchFolder(const ScratchFolder&) = delete;
  ScratchFolder& operator=(const ScratchFolder&) = delete;

  const std::filesystem::path& path() const { return path_; }

 private:
  static bool keep() {
    const char* value = std::getenv("DPM_KEEP_TEST_FILES");
    return value != nullptr && std::string(value) == "1";
  }
  std::filesystem::path path_;
};

}  // namespace dpm::test
