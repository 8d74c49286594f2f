#pragma once
// Builds runs from case text in tests, through the same loading path as `dpmapp run`.
#include <filesystem>
#include <fstream>
#include <string>

#include "case/load_case.hpp"
#include "engine/build_run.hpp"

namespace dpm::test {

inline std::filesystem::path sourceDir() { return DPM_SOURCE_DIR; }

inline std::filesystem::path scratchDir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("dpm_test_" + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

inline RunPlan planFromYaml(const std::string& name, const std::string& yaml, const BuildLimits& limits = {}) {
  const auto file = scratchDir(name) / (name + ".yaml");
  std::ofstream(file) << yaml;
  return buildRun(loadCase(file.string()), limits);
}

}  // namespace dpm::test
