#pragma once
// Spec pieces that several components share, declared once.
#include "core/box.hpp"
#include "params/params.hpp"
#include "params/spec.hpp"

namespace dpm {

Spec boxSpec();                                       // {min, max}
// The box of section `key`; throws CaseError when max is not above min in every axis.
Box readBox(const Params& p, const std::string& key);
// Output file names stay inside the run's folder: throws CaseError unless `key` is a plain file name.
void requirePlainFileName(const Params& p, const std::string& key);
// The key `wall`: a wall by its index in 'walls' (read with BuildContext::wallIndex).
void declareWallIndex(Spec& s);

}  // namespace dpm
