#include "params/common_specs.hpp"

#include "io/run_paths.hpp"

#include "core/diagnostics.hpp"

namespace dpm {

Spec boxSpec() {
  Spec s("box", "an axis-aligned box");
  s.vector("min", Dimension::Length(), "lower corner");
  s.vector("max", Dimension::Length(), "upper corner");
  return s;
}

void declareWallIndex(Spec& s) { s.integer("wall", "the wall's index in 'walls' (from 0)").in(Range::nonNegative()); }

Box readBox(const Params& p, const std::string& key) {
  const Params& b = p.section(key);
  if ((b.vector("max").array() <= b.vector("min").array()).any())
    throw CaseError(b.whereOf("max"), "'max' of '" + key + "' must be above 'min' in every axis");
  return {b.vector("min"), b.vector("max")};
}

void requirePlainFileName(const Params& p, const std::string& key) {
  if (!isPlainFileName(p.string(key)))
    throw CaseError(p.whereOf(key), "'" + key + "' must be a plain file name inside the run folder (no '/', no '..', "
                                    "not starting with '.'), got '" + p.string(key) + "'");
}

}  // namespace dpm
