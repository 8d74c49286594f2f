// Wall 'cylinder': an infinite circular cylinder; particles inside it (a drum, a pipe) or outside it (a
// shaft, a rod). Rotating it about its own axis makes a rotating drum.
#include <cmath>
#include <limits>
#include <numbers>

#include "core/diagnostics.hpp"
#include "engine/build_context.hpp"
#include "registry/factory.hpp"
#include "walls/wall.hpp"

namespace dpm {
namespace {

class CylinderWall final : public Wall {
 public:
  CylinderWall(int species, const Vec3& point, const Vec3& axis, double radius, bool inside, WallMotion motion)
      : Wall(species, point, std::move(motion)), axis_(axis.normalized()), radius_(radius), inside_(inside) {}

  bool invariantAlong(const Vec3& direction) const override {
    return std::abs(directionToWorld(axis_).dot(direction)) > 1 - 1e-9;
  }
  bool unbounded() const override { return true; }

  // The inside (distance from the axis below the radius, whichever side the particles are on): unbounded along
  // the axis. Its volume within a box is exact when the axis is a coordinate axis and the disc fits in the box.
  std::optional<WallSolid> solid() const override {
    const Vec3 a = directionToWorld(axis_), p = reference();
    const double r = radius_;
    WallSolid s;
    s.signedDistance = [a, p, r](const Vec3& x) {
      const Vec3 d = x - p;
      return (d - d.dot(a) * a).norm() - r;
    };
    const double inf = std::numeric_limits<double>::infinity();
    for (int i = 0; i < 3; ++i) {
      const bool across = a[i] == 0;  // normal to the axis: the cylinder reaches r either side of it
      s.bounds.min[i] = across ? p[i] - r : -inf;
      s.bounds.max[i] = across ? p[i] + r : inf;
    }
    s.volumeWithin = [a, p, r](const Box& box) -> std::optional<double> {
      for (int j = 0; j < 3; ++j) {
        if (std::abs(a[j]) != 1) continue;
        for (int i = 0; i < 3; ++i)
          if (i != j && (p[i] - r < box.min[i] || p[i] + r > box.max[i])) return std::nullopt;
        return std::numbers::pi * r * r * (box.max[j] - box.min[j]);
      }
      return std::nullopt;
    };
    return s;
  }

  SurfaceMesh surface(const Box& view) const override {
    // A tube as long as the view is wide, centred where the view's centre projects onto the axis.
    const Vec3 axis = directionToWorld(axis_);
    const Vec3 centre = reference() + (view.centre() - reference()).dot(axis) * axis;
    const double half = 0.5 * view.size().norm();
    const Vec3 u = axis.unitOrthogonal(), w = axis.cross(u);
    constexpr int kSegments = 48;
    SurfaceMesh mesh;
    for (int k = 0; k < kSegments; ++k) {
      const double phi = 2 * std::numbers::pi * k / kSegments;
      const Vec3 radial = radius_ * (std::cos(phi) * u + std::sin(phi) * w);
      mesh.points.push_back(centre - half * axis + radial);
      mesh.points.push_back(centre + half * axis + radial);
    }
    for (int k = 0; k < kSegments; ++k) {
      const int next = (k + 1) % kSegments;
      mesh.polygons.push_back({2 * k, 2 * next, 2 * next + 1, 2 * k + 1});
    }
    return mesh;
  }

 protected:
  void localContacts(const Vec3& x, double range, std::vector<WallContact>& out) const override {
    const Vec3 radial = x - x.dot(axis_) * axis_;
    const double rho = radial.norm();
    if (rho == 0) return;  // on the axis: no direction to push in (and never in contact for inside walls)
    const double d = inside_ ? radius_ - rho : rho - radius_;
    if (d < range) out.push_back({d, (inside_ ? -1.0 : 1.0) * radial / rho, 0});
  }

 private:
  Vec3 axis_;
  double radius_;
  bool inside_;
};

}  // namespace

void registerCylinderWall(Catalog& catalog) {
  Spec s("cylinder", "an infinite circular cylinder; particles inside (drum, pipe) or outside (shaft)");
  s.vector("point", Dimension::Length(), "a point on the axis at t = 0; the reference point of its motion");
  s.vector("axis", Dimension::none(), "direction of the axis (normalised on load)");
  s.real("radius", Dimension::Length(), "radius of the cylinder").in(Range::positive());
  s.choice("particles", {"inside", "outside"}, "which side of the surface the particles are on").byDefault("inside");
  s.reference("species", "species", "the material of the wall");
  declareMotion(s);
  Factory<Wall>::add(catalog, "wall", std::move(s), [](const Params& p, BuildContext& context) {
    if (p.vector("axis").norm() == 0) throw CaseError(p.whereOf("axis"), "'axis' of a cylinder must not be zero");
    return std::make_unique<CylinderWall>(context.speciesIndex(p, "species"), p.vector("point"), p.vector("axis"),
                                          p.real("radius"), p.string("particles") == "inside", WallMotion::fromParams(p));
  });
}

}  // namespace dpm
