#pragma once
// Builds the run's protocol from the case's `measurements` and `events` (nullptr when it has neither).
#include <memory>

#include "params/params.hpp"
#include "protocol/protocol.hpp"

namespace dpm {

class BuildContext;
class Diagnostics;
class Spec;

std::unique_ptr<Protocol> buildProtocol(const Params& root, BuildContext& context, Diagnostics& errors);
Spec eventSpec();       // the `events` items, for the case's spec
Spec controllerSpec();  // the `controllers` items

}  // namespace dpm
