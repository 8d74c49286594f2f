// Region 'cylinder': a finite cylinder about an axis, optionally hollow (a radial range) and cut to an angular
// sector: a drum's lower half, an annulus of a shear cell, a wedge of a silo.
#include <cmath>
#include <numbers>

#include "core/diagnostics.hpp"
#include "core/text.hpp"
#include "regions/region.hpp"
#include "registry/factory.hpp"

namespace dpm {
namespace {

constexpr double kFullTurn = 2 * std::numbers::pi;

struct CylinderShape {
  Vec3 point, axis;             // axis: unit
  Vec3 zero, quarter;           // unit, normal to the axis: where angles 0 and 90 degrees point
  double rMin, rMax;
  double axialMin, axialMax;    // along the axis from `point`
  double startAngle, span;      // the sector: from startAngle counter-clockwise about the axis; span 2 pi: none
  bool sector() const { return span < kFullTurn; }
};

class CylinderRegion final : public Region {
 public:
  CylinderRegion(const CylinderShape& shape, SourceLocation where) : Region(std::move(where)), c_(shape) {}

  bool contains(const Vec3& x) const override {
    const Vec3 d = x - c_.point;
    const double s = d.dot(c_.axis);
    if (s < c_.axialMin || s > c_.axialMax) return false;
    const double u = d.dot(c_.zero), w = d.dot(c_.quarter), rho2 = u * u + w * w;
    if (rho2 > c_.rMax * c_.rMax || rho2 < c_.rMin * c_.rMin) return false;
    return !c_.sector() || inSector(u, w);
  }

  // The largest of the signed distances of the three solids whose intersection this is: the slab between the
  // axial limits, the annulus and the wedge. Exact inside; a bound outside.
  double signedDistance(const Vec3& x) const override {
    const Vec3 d = x - c_.point;
    const double s = d.dot(c_.axis);
    const double u = d.dot(c_.zero), w = d.dot(c_.quarter), rho = std::hypot(u, w);
    double sd = std::max(s - c_.axialMax, c_.axialMin - s);
    sd = std::max(sd, rho - c_.rMax);
    if (c_.rMin > 0) sd = std::max(sd, c_.rMin - rho);
    if (c_.sector()) {
      // The wedge's surface is two half-planes from the axis, at the sector's two edge angles.
      const double edge = std::min(distanceToHalfPlane(u, w, c_.startAngle),
                                   distanceToHalfPlane(u, w, c_.startAngle + c_.span));
      sd = std::max(sd, inSector(u, w) ? -edge : edge);
    }
    return sd;
  }

  // The box around the full cylinder (the sector and the hole only make the region smaller).
  Box bounds() const override {
    const Vec3 a = c_.point + c_.axialMin * c_.axis, b = c_.point + c_.axialMax * c_.axis;
    Box box;
    for (int i = 0; i < 3; ++i) {
      const double reach = c_.rMax * std::sqrt(std::max(0.0, 1 - c_.axis[i] * c_.axis[i]));
      box.min[i] = std::min(a[i], b[i]) - reach;
      box.max[i] = std::max(a[i], b[i]) + reach;
    }
    return box;
  }

 protected:
  std::optional<RegionVolume> analyticVolume() const override {
    return RegionVolume{0.5 * c_.span * (c_.rMax * c_.rMax - c_.rMin * c_.rMin) * (c_.axialMax - c_.axialMin)};
  }

 private:
  bool inSector(double u, double w) const {
    const double turned = std::fmod(std::atan2(w, u) - c_.startAngle, kFullTurn);
    return (turned < 0 ? turned + kFullTurn : turned) <= c_.span;
  }
  // In the plane normal to the axis: from (u, w) to the half-plane from the axis at `angle`.
  static double distanceToHalfPlane(double u, double w, double angle) {
    const double along = u * std::cos(angle) + w * std::sin(angle);
    return along >= 0 ? std::abs(w * std::cos(angle) - u * std::sin(angle)) : std::hypot(u, w);
  }

  CylinderShape c_;
};

// Angle zero's default: the coordinate axis after the cylinder axis's main direction (x for an axis along z,
// y for x, z for y), so that angles about z are the usual polar angle in the xy plane.
Vec3 defaultZero(const Vec3& axis) {
  int main = 0;
  axis.cwiseAbs().maxCoeff(&main);
  return Vec3::Unit((main + 1) % 3);
}

std::unique_ptr<Region> makeCylinder(const Params& p) {
  CylinderShape c;
  c.point = p.vector("point");
  if (!(p.vector("axis").norm() > 0)) throw CaseError(p.whereOf("axis"), "'axis' of a cylinder region must not be zero");
  c.axis = p.vector("axis").normalized();
  c.rMin = p.real("r_min");
  c.rMax = p.real("r_max");
  if (c.rMin >= c.rMax)
    throw CaseError(p.whereOf("r_min"), "'r_min' (" + formatNumber(c.rMin) + " m) of a cylinder region must be below 'r_max' (" +
                                            formatNumber(c.rMax) + " m)");
  c.axialMin = p.real("axial_min");
  c.axialMax = p.real("axial_max");
  if (c.axialMin >= c.axialMax)
    throw CaseError(p.whereOf("axial_min"), "'axial_min' (" + formatNumber(c.axialMin) +
                                                " m) of a cylinder region must be below 'axial_max' (" +
                                                formatNumber(c.axialMax) + " m)");
  const Vec3 zero = p.has("angle_zero") ? p.vector("angle_zero") : defaultZero(c.axis);
  const Vec3 normalPart = zero - zero.dot(c.axis) * c.axis;
  if (!(normalPart.norm() > 1e-9 * zero.norm()))
    throw CaseError(p.whereOf("angle_zero"), "'angle_zero' of a cylinder region must not be parallel to its axis");
  c.zero = normalPart.normalized();
  c.quarter = c.axis.cross(c.zero);
  if (p.has("start_angle") != p.has("end_angle"))
    throw CaseError(p.whereOf(p.has("start_angle") ? "start_angle" : "end_angle"),
                    "give both 'start_angle' and 'end_angle' of a cylinder region's sector, or neither");
  c.startAngle = p.has("start_angle") ? p.real("start_angle") : 0.0;
  c.span = p.has("end_angle") ? p.real("end_angle") - c.startAngle : kFullTurn;
  if (!(c.span > 0) || c.span > kFullTurn * (1 + 1e-12))
    throw CaseError(p.whereOf("end_angle"), "the sector of a cylinder region from 'start_angle' to 'end_angle' must "
                                            "turn by more than 0 and at most 360 deg, got " +
                                                formatNumber(c.span * 180 / std::numbers::pi) + " deg");
  c.span = std::min(c.span, kFullTurn);
  return std::make_unique<CylinderRegion>(c, p.where);
}

}  // namespace

void registerCylinderRegion(Catalog& catalog) {
  Spec s("cylinder", "a finite cylinder about an axis, optionally hollow (r_min) and cut to an angular sector");
  s.vector("point", Dimension::Length(), "a point on the axis: axial positions are measured from it");
  s.vector("axis", Dimension::none(), "direction of the axis (normalised on load)");
  s.real("r_min", Dimension::Length(), "inner radius: points nearer the axis are outside (0: a solid cylinder)")
      .byDefault("0")
      .in(Range::nonNegative());
  s.real("r_max", Dimension::Length(), "outer radius").in(Range::positive());
  s.real("axial_min", Dimension::Length(), "lower end: position along the axis from 'point'");
  s.real("axial_max", Dimension::Length(), "upper end: position along the axis from 'point'");
  s.real("start_angle", Dimension::Angle(),
         "the sector starts at this angle about the axis, measured from 'angle_zero' (default: no sector)")
      .optional();
  s.real("end_angle", Dimension::Angle(),
         "the sector ends at this angle, counter-clockwise (right-handed about the axis) from 'start_angle', at "
         "most 360 deg further")
      .optional();
  s.vector("angle_zero", Dimension::none(),
           "the direction of angle 0, projected normal to the axis (default: x for an axis along z, y for x, z for y)")
      .optional();
  Factory<Region>::add(catalog, "region", std::move(s),
                       [](const Params& p, BuildContext&) -> std::unique_ptr<Region> { return makeCylinder(p); });
}

}  // namespace dpm
