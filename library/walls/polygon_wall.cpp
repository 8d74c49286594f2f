// Wall 'polygon': a finite flat convex polygon (a bounded plane, a chute bottom, a plate), touched from
// either side. Built as a fan of triangles on the triangle-wall machinery.
#include "core/diagnostics.hpp"
#include "engine/build_context.hpp"
#include "registry/factory.hpp"
#include "walls/triangle_wall.hpp"

namespace dpm {

void registerPolygonWall(Catalog& catalog) {
  Spec s("polygon", "a finite flat convex polygon given by its corners in order (at least 3), touched from both sides");
  s.vectors("corners", Dimension::Length(), "the corners, in order around the polygon, at t = 0");
  s.reference("species", "species", "the material of the wall");
  s.vector("rotation_centre", Dimension::Length(), "reference point of the motion (default: the first corner)").optional();
  declareMotion(s);
  Factory<Wall>::add(catalog, "wall", std::move(s), [](const Params& p, BuildContext& context) {
    const auto& corners = p.vectors("corners");
    if (corners.size() < 3) throw CaseError(p.whereOf("corners"), "a polygon needs at least 3 corners");
    const Vec3 normal = (corners[1] - corners[0]).cross(corners[2] - corners[0]);
    if (normal.norm() == 0) throw CaseError(p.whereOf("corners"), "the first three corners of the polygon are on a line");
    const double scale = (corners[1] - corners[0]).norm();
    std::vector<Triangle> fan;
    for (std::size_t k = 1; k + 1 < corners.size(); ++k) {
      if (std::abs((corners[k + 1] - corners[0]).dot(normal.normalized())) > 1e-9 * scale)
        throw CaseError(p.whereOf("corners"), "the corners of the polygon are not in one plane (corners[" +
                                                  std::to_string(k + 1) + "])");
      fan.push_back({corners[0], corners[k], corners[k + 1]});
    }
    return std::make_unique<TriangleWall>(context.speciesIndex(p, "species"), std::move(fan),
                                          p.has("rotation_centre") ? p.vector("rotation_centre") : corners[0],
                                          WallMotion::fromParams(p));
  });
}

}  // namespace dpm
