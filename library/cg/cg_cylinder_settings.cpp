// The keys of a cylindrical coarse-graining stage (coordinates: cylindrical; docs/coarse-graining.md): the axis,
// the [r, theta, z] ranges, what is averaged; checked against the domain and its periodic directions.
#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <numbers>

#include "cg/cg_settings.hpp"
#include "core/diagnostics.hpp"
#include "core/text.hpp"
#include "engine/build_context.hpp"
#include "params/params.hpp"
#include "params/spec.hpp"

namespace dpm {
namespace {

constexpr double kTurn = 2 * std::numbers::pi;
const char* const kCylinderKeys[] = {"axis", "r_range", "theta_range", "z_range"};

// The directions resolved (0 = r, 1 = theta, 2 = z) by each cylindrical average. r is averaged only together with
// theta: an average over r at fixed theta would be a kernel on a cone's surface.
const std::map<std::string, std::vector<int>>& cylindricalAverages() {
  static const std::map<std::string, std::vector<int>> m = {{"none", {0, 1, 2}}, {"z", {0, 1}},   {"theta", {0, 2}},
                                                            {"theta_z", {0}},     {"r_theta", {2}}, {"r_theta_z", {}}};
  return m;
}

// theta = 0 by default: the Cartesian axis least aligned with the cylinder's (x before y before z on a tie),
// made perpendicular to it: x for an axis along z, y for one along x, z for one in the x-y plane.
Vec3 defaultThetaZero(const Vec3& n) {
  int a = 0;
  for (int b = 1; b < 3; ++b)
    if (std::abs(n[b]) < std::abs(n[a])) a = b;
  const Vec3 e = Vec3::Unit(a);
  return e - e.dot(n) * n;
}

// A [low, high] pair (default: the given one), low < high.
std::pair<double, double> readRange(const Params& p, const char* key, double lo, double hi, Diagnostics& errors) {
  if (!p.has(key)) return {lo, hi};
  const auto& v = p.reals(key);
  if (v.size() != 2) {
    errors.error(p.whereOf(key), std::string("'") + key + "' is [low, high]: give two values, got " + std::to_string(v.size()));
    return {lo, hi};
  }
  if (!(v[0] < v[1])) errors.error(p.whereOf(key), std::string("'") + key + "' must rise: [" + formatNumber(v[0]) +
                                                       ", " + formatNumber(v[1]) + "] is [low, high]");
  return {v[0], v[1]};
}

}  // namespace

const char* cgAxisName(const CgSettings& s, int axis) {
  static const char* const cartesian[3] = {"x", "y", "z"};
  static const char* const cylindrical[3] = {"r", "theta", "z"};
  return (s.coordinates == CgCoordinates::Cylindrical ? cylindrical : cartesian)[axis];
}

const char* cgAxisUnit(const CgSettings& s, int axis) {
  return s.coordinates == CgCoordinates::Cylindrical && axis == 1 ? "rad" : "m";
}

void declareCgCylinderKeys(Spec& s) {
  Spec axis("axis", "the axis of cylindrical coordinates");
  axis.vector("point", Dimension::Length(), "a point on the axis, where z = 0");
  axis.vector("direction", Dimension::none(), "the axis' direction (normalised on load): z grows along it and theta "
                                              "turns about it right-handed");
  axis.vector("theta_zero", Dimension::none(),
              "the direction of theta = 0, made perpendicular to the axis (default: the Cartesian axis least aligned "
              "with the cylinder's, x before y before z: x for an axis along z)")
      .optional();
  s.section("axis", std::move(axis), "coordinates: cylindrical: the axis that r, theta and z are measured about")
      .optional();
  s.reals("r_range", Dimension::Length(),
          "coordinates: cylindrical: [r_min, r_max], the grid's radial extent or the averaged range (default: from 0 "
          "to the farthest the domain reaches from the axis)")
      .optional();
  s.reals("theta_range", Dimension::Angle(),
          "coordinates: cylindrical: [theta_min, theta_max], at most a turn, in radians or with a unit ([0, 90 deg]); "
          "default [0, 360 deg]")
      .optional();
  s.reals("z_range", Dimension::Length(),
          "coordinates: cylindrical: [z_min, z_max] along the axis from its point (default: the domain's extent along "
          "the axis)")
      .optional();
}

void refuseCgCylinderKeys(const Params& p, Diagnostics& errors) {
  for (const char* key : kCylinderKeys)
    if (p.has(key)) errors.error(p.whereOf(key), std::string("'") + key + "' is for coordinates: cylindrical");
}

void readCgCylinderGeometry(const Params& p, const BuildContext& context, const std::string& average, CgSettings& s,
                            Diagnostics& errors) {
  for (const char* key : {"min", "max"})
    if (p.has(key))
      errors.error(p.whereOf(key), std::string("'") + key + "' is a corner of a Cartesian grid; with coordinates: "
                                   "cylindrical give r_range, theta_range and z_range");
  const auto& averages = cylindricalAverages();
  if (const auto it = averages.find(average); it != averages.end())
    s.resolved = it->second;
  else
    errors.error(p.whereOf("average"), "average: " + average + " is for cartesian coordinates; cylindrical ones "
                                       "average over none, z, theta, theta_z, r_theta or r_theta_z (r only with theta)");
  if (!p.has("axis")) {
    errors.error(p.whereOf("coordinates"),
                 "coordinates: cylindrical needs 'axis: {point: [x, y, z], direction: [x, y, z]}', the axis that r, "
                 "theta and z are measured about");
    return;
  }
  const Params& axis = p.section("axis");
  const Vec3 direction = axis.vector("direction");
  if (!(direction.norm() > 1e-12)) {
    errors.error(axis.whereOf("direction"), "the axis' direction is zero: give the direction it points in");
    return;
  }
  const Vec3 n = direction.normalized();
  Vec3 zero = defaultThetaZero(n);
  if (axis.has("theta_zero")) {
    const Vec3 t = axis.vector("theta_zero");
    zero = t - t.dot(n) * n;
    if (!(zero.norm() > 1e-9 * t.norm())) {
      errors.error(axis.whereOf("theta_zero"), "theta_zero " + formatVector(t) + " is along the axis (or zero): give "
                                               "a direction across it");
      return;
    }
  }
  s.axisPoint = axis.vector("point");
  s.axisDirection = n;
  s.thetaZero = zero.normalized();

  const Box& domain = context.domain;
  for (int a = 0; a < 3; ++a) {
    if (!context.topology.periodic[static_cast<std::size_t>(a)]) continue;
    if (std::abs(n[a]) < 1 - 1e-12) {
      errors.error(axis.whereOf("direction"),
                   "the domain is periodic along " + std::string(1, char('x' + a)) + ", and the axis " +
                       formatVector(n) + " is not: cylindrical coordinates need the axis along the periodic direction "
                       "(a periodic face across the cylinder would cut its rings)");
      continue;
    }
    s.axialPeriodic = true;
    s.axialPeriod = domain.size()[a];
    s.axialPeriodStart = n[a] > 0 ? domain.min[a] - s.axisPoint[a] : s.axisPoint[a] - domain.max[a];
  }

  // The domain's reach: its corners' largest distance from the axis and their extent along it (the box is convex).
  double reach = 0, zLo = std::numeric_limits<double>::infinity(), zHi = -zLo;
  for (int k = 0; k < 8; ++k) {
    const Vec3 corner((k & 1 ? domain.max : domain.min).x(), (k & 2 ? domain.max : domain.min).y(),
                      (k & 4 ? domain.max : domain.min).z());
    const Vec3 d = corner - s.axisPoint;
    const double z = d.dot(n);
    reach = std::max(reach, (d - z * n).norm());
    zLo = std::min(zLo, z), zHi = std::max(zHi, z);
  }
  const double slack = 1e-12 * std::max(reach, zHi - zLo);
  const auto [rLo, rHi] = readRange(p, "r_range", 0.0, reach, errors);
  const auto [thetaLo, thetaHi] = readRange(p, "theta_range", 0.0, kTurn, errors);
  const auto [zMin, zMax] = readRange(p, "z_range", zLo, zHi, errors);
  if (rLo < 0) errors.error(p.whereOf("r_range"), "r_range starts below r = 0: " + formatNumber(rLo) + " m");
  if (rHi > reach + slack)
    errors.error(p.whereOf("r_range"), "the grid does not fit the domain: r_range reaches " + formatNumber(rHi) +
                                           " m from the axis, and the domain at most " + formatNumber(reach) + " m");
  if (thetaHi - thetaLo > kTurn * (1 + 1e-12))
    errors.error(p.whereOf("theta_range"), "theta_range spans " + formatNumber((thetaHi - thetaLo) * 180 / std::numbers::pi) +
                                               " degrees, more than a turn");
  if (zMin < zLo - slack || zMax > zHi + slack)
    errors.error(p.whereOf("z_range"), "the grid does not fit the domain along the axis: z_range [" + formatNumber(zMin) +
                                           ", " + formatNumber(zMax) + "] m against the domain's [" + formatNumber(zLo) +
                                           ", " + formatNumber(zHi) + "] m");
  s.bounds.min = Vec3(rLo, thetaLo, zMin);
  s.bounds.max = Vec3(rHi, thetaHi, zMax);
}

}  // namespace dpm
