#pragma once
// What `dpmapp --version` prints: the release and the git revision it was built from.
#include <string>

namespace dpm {

std::string versionText();  // "0.1.0 (git 1a2b3c4d5e6f)"

}  // namespace dpm
