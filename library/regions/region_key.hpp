#pragma once
// How a component declares a key that takes a region: any region kind, and a map without 'type' is a box, so
// that `region: {min: [...], max: [...]}` means what it meant before regions had types.
#include "params/spec.hpp"

namespace dpm {

inline ParamSpec& regionKey(Spec& spec, std::string name, std::string doc) {
  return spec.component(std::move(name), "region", std::move(doc) + " (a map without 'type' is a box {min, max})")
      .omittedTypeIs("box");
}

}  // namespace dpm
