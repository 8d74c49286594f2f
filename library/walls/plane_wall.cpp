#include "walls/plane_wall.hpp"

#include <algorithm>
#include <cmath>

#include "core/diagnostics.hpp"
#include "engine/build_context.hpp"
#include "registry/factory.hpp"

namespace dpm {

PlaneWall::PlaneWall(int species, const Vec3& point, const Vec3& normal, WallMotion motion)
    : Wall(species, point, std::move(motion)), normal_(normal.normalized()) {}

void PlaneWall::localContacts(const Vec3& x, double range, std::vector<WallContact>& out) const {
  const double d = x.dot(normal_);
  if (d < range) out.push_back({d, normal_, 0});
}

SurfaceMesh PlaneWall::surface(const Box& view) const {
  const Vec3 point_ = point(), normal_ = normal();
  // The polygon where the plane cuts the view box: intersect the 12 box edges, order by angle.
  std::vector<Vec3> corners;
  for (int c = 0; c < 8; ++c)
    corners.emplace_back(c & 1 ? view.max.x() : view.min.x(), c & 2 ? view.max.y() : view.min.y(),
                         c & 4 ? view.max.z() : view.min.z());
  // Corners on the plane (a wall on a face of the view), and crossings of the edges that straddle it.
  const double tolerance = 1e-12 * view.size().norm();
  std::vector<Vec3> cut;
  for (int a = 0; a < 8; ++a) {
    const double da = (corners[a] - point_).dot(normal_);
    if (std::abs(da) <= tolerance) cut.push_back(corners[a]);
    for (int bit = 1; bit < 8; bit <<= 1) {
      const int b = a | bit;
      if (b == a) continue;
      const double db = (corners[b] - point_).dot(normal_);
      if (std::abs(da) <= tolerance || std::abs(db) <= tolerance || (da < 0) == (db < 0)) continue;
      cut.push_back(corners[a] + (corners[b] - corners[a]) * (da / (da - db)));
    }
  }
  SurfaceMesh mesh;
  if (cut.size() < 3) {  // the plane misses the view: draw a square of the view's size at the plane
    const Vec3 centre = view.centre() - (view.centre() - point_).dot(normal_) * normal_;
    const Vec3 u = normal_.unitOrthogonal(), w = normal_.cross(u);
    const double h = 0.5 * view.size().norm();
    cut = {centre + h * (u + w), centre + h * (-u + w), centre + h * (-u - w), centre + h * (u - w)};
  }
  Vec3 centroid = Vec3::Zero();
  for (const auto& p : cut) centroid += p;
  centroid /= static_cast<double>(cut.size());
  const Vec3 u = normal_.unitOrthogonal(), w = normal_.cross(u);
  std::sort(cut.begin(), cut.end(), [&](const Vec3& p, const Vec3& q) {
    return std::atan2((p - centroid).dot(w), (p - centroid).dot(u)) <
           std::atan2((q - centroid).dot(w), (q - centroid).dot(u));
  });
  mesh.points = cut;
  mesh.polygons.emplace_back();
  for (std::size_t i = 0; i < cut.size(); ++i) mesh.polygons[0].push_back(static_cast<int>(i));
  return mesh;
}

void registerPlaneWall(Catalog& catalog) {
  Spec s("plane", "an infinite plane wall; particles are on the side its normal points to");
  s.vector("point", Dimension::Length(), "a point on the plane at t = 0; the reference point of its motion");
  s.vector("normal", Dimension::none(), "normal pointing towards the particles (normalised on load)");
  s.reference("species", "species", "the material of the wall");
  declareMotion(s);
  Factory<Wall>::add(catalog, "wall", std::move(s), [](const Params& p, BuildContext& context) {
    if (p.vector("normal").norm() == 0) throw CaseError(p.whereOf("normal"), "'normal' of a plane must not be zero");
    return std::make_unique<PlaneWall>(context.speciesIndex(p, "species"), p.vector("point"), p.vector("normal"),
                                       WallMotion::fromParams(p));
  });
}

}  // namespace dpm
