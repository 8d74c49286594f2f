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
Spec parameterSpec();   // the `parameters` items
// The case's `parameters` (read before validation, expr/parameters.hpp, which leaves out the bad ones): names that
// are not identifiers, are taken by expressions or are given twice.
void checkParameters(const Params& root, Diagnostics& errors);

}  // namespace dpm
