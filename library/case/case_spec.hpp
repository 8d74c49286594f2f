#pragma once
// The case language: the top-level sections of a case file.
#include "params/spec.hpp"

namespace dpm {

const Spec& caseSpec();

}  // namespace dpm
