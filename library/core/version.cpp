#include "core/version.hpp"

namespace dpm {

// DPM_VERSION and DPM_GIT_REVISION are defined for this file by library/CMakeLists.txt.
std::string versionText() { return std::string(DPM_VERSION) + " (git " + DPM_GIT_REVISION + ")"; }

}  // namespace dpm
