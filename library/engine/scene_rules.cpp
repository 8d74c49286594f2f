#include "engine/scene_rules.hpp"

#include <algorithm>
#include <limits>
#include <string>

#include "core/text.hpp"

namespace dpm {

void checkWallsAgainstPeriodicAxes(const std::vector<std::unique_ptr<Wall>>& walls, const ParamsList& wallParams,
                                   const Box& domain, const Topology& topology, Diagnostics& errors) {
  const double tolerance = 1e-9 * domain.size().maxCoeff();
  for (std::size_t k = 0; k < walls.size() && k < wallParams.size(); ++k) {
    const Wall& wall = *walls[k];
    for (int a = 0; a < 3; ++a) {
      if (!topology.periodic[static_cast<std::size_t>(a)]) continue;
      Vec3 axis = Vec3::Zero();
      axis[a] = 1;
      if (wall.invariantAlong(axis)) continue;
      const std::string name = std::string(1, char('x' + a));
      const std::string which = "walls[" + std::to_string(k) + "] ('" + wallParams[k].type + "')";
      const std::string fix = "; make the wall parallel to " + name + " or remove the periodic boundary in " + name;
      if (wall.unbounded()) {
        errors.error(wallParams[k].where, which + " crosses the periodic axis " + name +
                                              ": particles leaving through a periodic face would re-enter behind it" + fix);
        continue;
      }
      double lo = std::numeric_limits<double>::infinity(), hi = -lo;
      for (const Vec3& p : wall.surface(domain).points) lo = std::min(lo, p[a]), hi = std::max(hi, p[a]);
      if (lo < domain.min[a] - tolerance || hi > domain.max[a] + tolerance)
        errors.error(wallParams[k].where,
                     which + " reaches beyond the domain along the periodic axis " + name + " (it spans " +
                         formatNumber(lo) + " to " + formatNumber(hi) + " m, the period " + formatNumber(domain.min[a]) +
                         " to " + formatNumber(domain.max[a]) + " m): walls have no periodic images" + fix +
                         ", or keep it within the period");
    }
  }
}

}  // namespace dpm
