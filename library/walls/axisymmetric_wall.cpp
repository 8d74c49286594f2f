// Wall 'axisymmetric': a surface of revolution about an axis, defined by a profile of (radius, height)
// points: a cone (two points), a funnel, a hopper with a cylindrical section, a bottle neck. Exact: the
// distance is computed in the (radial, axial) half-plane of the particle, to each segment of the profile.
// A thin shell, touched from either side.
#include <cmath>
#include <numbers>

#include "core/diagnostics.hpp"
#include "engine/build_context.hpp"
#include "registry/factory.hpp"
#include "walls/wall.hpp"

namespace dpm {
namespace {

struct ProfilePoint {
  double r, z;
};

class AxisymmetricWall final : public Wall {
 public:
  AxisymmetricWall(int species, const Vec3& point, const Vec3& axis, std::vector<ProfilePoint> profile, WallMotion motion)
      : Wall(species, point, std::move(motion)), axis_(axis.normalized()), profile_(std::move(profile)) {}

  SurfaceMesh surface(const Box&) const override {
    const Vec3 u = axis_.unitOrthogonal(), w = axis_.cross(u);
    constexpr int kSegments = 48;
    SurfaceMesh mesh;
    for (const auto& q : profile_)
      for (int k = 0; k < kSegments; ++k) {
        const double phi = 2 * std::numbers::pi * k / kSegments;
        mesh.points.push_back(toWorld(q.z * axis_ + q.r * (std::cos(phi) * u + std::sin(phi) * w)));
      }
    for (std::size_t s = 0; s + 1 < profile_.size(); ++s)
      for (int k = 0; k < kSegments; ++k) {
        const int a = static_cast<int>(s) * kSegments, b = a + kSegments, next = (k + 1) % kSegments;
        mesh.polygons.push_back({a + k, a + next, b + next, b + k});
      }
    return mesh;
  }

 protected:
  void localContacts(const Vec3& x, double range, std::vector<WallContact>& out) const override {
    const double z = x.dot(axis_);
    const Vec3 radial = x - z * axis_;
    const double rho = radial.norm();
    const Vec3 er = rho > 0 ? Vec3(radial / rho) : axis_.unitOrthogonal();
    double lastR = -1, lastZ = 0;  // the previous segment's closest point, to count a shared vertex once
    for (std::uint32_t s = 0; s + 1 < profile_.size(); ++s) {
      const ProfilePoint &a = profile_[s], &b = profile_[s + 1];
      const double dr = b.r - a.r, dz = b.z - a.z;
      const double t = std::clamp(((rho - a.r) * dr + (z - a.z) * dz) / (dr * dr + dz * dz), 0.0, 1.0);
      const double qr = a.r + t * dr, qz = a.z + t * dz;
      const double er2 = rho - qr, ez2 = z - qz;
      const double d = std::hypot(er2, ez2);
      if (d >= range || d == 0) continue;
      if (qr == lastR && qz == lastZ) continue;
      lastR = qr;
      lastZ = qz;
      out.push_back({d, (er2 * er + ez2 * axis_) / d, s});
    }
  }

 private:
  Vec3 axis_;
  std::vector<ProfilePoint> profile_;
};

}  // namespace

void registerAxisymmetricWall(Catalog& catalog) {
  Spec s("axisymmetric",
         "a surface of revolution (cone, funnel, hopper) from a profile of radii at heights along an axis; a cone "
         "is two points, e.g. radii [0.05, 0.01], heights [0.1, 0]");
  s.vector("point", Dimension::Length(), "origin of the heights on the axis at t = 0; the reference point of its motion");
  s.vector("axis", Dimension::none(), "direction of the axis (normalised on load)");
  s.reals("radii", Dimension::Length(), "profile: distance from the axis at each point").in(Range::nonNegative());
  s.reals("heights", Dimension::Length(), "profile: position along the axis at each point");
  s.reference("species", "species", "the material of the wall");
  declareMotion(s);
  Factory<Wall>::add(catalog, "wall", std::move(s), [](const Params& p, BuildContext& context) {
    const auto &radii = p.reals("radii"), &heights = p.reals("heights");
    if (radii.size() != heights.size())
      throw CaseError(p.whereOf("heights"), "'heights' must have one entry per radius (" + std::to_string(radii.size()) + ")");
    if (radii.size() < 2) throw CaseError(p.whereOf("radii"), "the profile needs at least 2 points");
    if (p.vector("axis").norm() == 0) throw CaseError(p.whereOf("axis"), "'axis' must not be zero");
    std::vector<ProfilePoint> profile;
    for (std::size_t k = 0; k < radii.size(); ++k) {
      if (k && radii[k] == radii[k - 1] && heights[k] == heights[k - 1])
        throw CaseError(p.whereOf("radii"), "profile points [" + std::to_string(k - 1) + "] and [" + std::to_string(k) +
                                                "] of 'radii' and 'heights' coincide");
      profile.push_back({radii[k], heights[k]});
    }
    return std::make_unique<AxisymmetricWall>(context.speciesIndex(p, "species"), p.vector("point"), p.vector("axis"),
                                              std::move(profile), WallMotion::fromParams(p));
  });
}

}  // namespace dpm
