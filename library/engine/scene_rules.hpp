#pragma once
// Rules a scene obeys at load time, beyond what each component checks of its own keys. Particles start inside
// the domain (the inserters check their regions and positions). Walls and periodic axes: a particle that
// leaves through a periodic face comes back through the opposite one, and walls have no periodic images, so a
// wall may meet a periodic axis only if it is unchanged by a shift along it (a plane parallel to the axis, a
// cylinder about it, a prism along it) or if it is bounded and lies within the domain along it. Otherwise a
// particle would wrap round behind the wall. Checked at t = 0: a moving wall is checked where it starts.
#include <memory>
#include <vector>

#include "boundaries/boundary.hpp"
#include "core/box.hpp"
#include "core/diagnostics.hpp"
#include "params/params.hpp"
#include "walls/wall.hpp"

namespace dpm {

void checkWallsAgainstPeriodicAxes(const std::vector<std::unique_ptr<Wall>>& walls, const ParamsList& wallParams,
                                   const Box& domain, const Topology& topology, Diagnostics& errors);

}  // namespace dpm
