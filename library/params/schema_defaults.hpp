#pragma once
// The machine-readable `default` of a parameter in the JSON Schema: its declared default text ("0 0 0",
// "1800 s", "false") as the JSON value a user would write in YAML ([0, 0, 0], "1800 s", false), so that an
// editor can insert it and a validator accepts it.
#include <optional>

#include <nlohmann/json.hpp>

#include "params/spec.hpp"

namespace dpm {

// nullopt when the parameter has no default (required, optional without one, sections and components).
std::optional<nlohmann::json> defaultJson(const ParamSpec& p);

}  // namespace dpm
