// Issue 11, independent references for the axisymmetric and mesh walls: every expected value is computed here
// from the geometry the case describes (a polyline in the (r, z) half-plane, an axis-aligned box, the
// analytic motion) or from Newton's law, never from the code's own output.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <numbers>

#include "case_helpers.hpp"
#include "walls/triangle_wall.hpp"

using namespace dpm;
using test::contactsOf;

namespace {

// A case with one small particle far from everything, the given walls and contact law; `files` are written
// next to the case file (meshes), `settings` go into 'simulation'.
RunPlan scene(const std::string& name, const std::string& walls, const std::string& settings = "",
              const std::string& particle = "{type: particle, species: s, radius: 0.01, position: [0.9, 0.9, 0.9]}",
              const std::string& law = "{normal: {type: linear_spring_dashpot, stiffness: 100}}",
              const std::vector<std::pair<std::string, std::string>>& files = {}) {
  const test::ScratchFolder folder(name);
  for (const auto& [file, bytes] : files) std::ofstream(folder.path() / file, std::ios::binary) << bytes;
  const std::string yaml = "simulation: {end_time: 1, time_step: 1e-5, domain: {min: [-1, -1, -1], max: [1, 1, 1]}" +
                           settings + "}\nspecies: [{name: s, density: 1000}]\ncontact_laws: [" + law +
                           "]\nparticles: [" + particle + "]\nwalls: [" + walls + "]\n";
  std::ofstream(folder.path() / (name + ".yaml")) << yaml;
  return buildRun(loadCase((folder.path() / (name + ".yaml")).string()));
}

// ---- the funnel: cylinder r = 0.3 (z 1 .. 0.6), cone to r = 0.1 (z 0.6 .. 0.3), cylinder r = 0.1 (z 0.3 .. 0) ----
struct RZ {
  double r, z;
};
const std::vector<RZ> kFunnel = {{0.3, 1.0}, {0.3, 0.6}, {0.1, 0.3}, {0.1, 0.0}};
const Vec3 kFunnelPoint(0.05, -0.02, -0.4);  // origin of the heights: the wall is off the world origin
const std::string kFunnelWall =
    "{type: axisymmetric, species: s, point: [0.05, -0.02, -0.4], axis: [0, 0, 1], radii: [0.3, 0.3, 0.1, 0.1], "
    "heights: [1.0, 0.6, 0.3, 0.0]}";

// Closest point of segment ab to p in the plane (the textbook projection clamped to [0, 1]).
RZ closestOnSegment(RZ p, RZ a, RZ b) {
  const double dr = b.r - a.r, dz = b.z - a.z;
  const double t = std::clamp(((p.r - a.r) * dr + (p.z - a.z) * dz) / (dr * dr + dz * dz), 0.0, 1.0);
  return {a.r + t * dr, a.z + t * dz};
}

// The reference: distance from a world point to the surface of revolution = distance from (rho, z) to the
// profile polyline in the half-plane through the point (the closest point of a surface of revolution lies in
// the half-plane of the point: |x - q|^2 = rho^2 + r^2 - 2 rho r cos(dphi) + dz^2 is least at dphi = 0).
// Returns the distance and the 3-D unit normal from the surface towards the point.
std::pair<double, Vec3> funnelReference(const Vec3& x) {
  const Vec3 local = x - kFunnelPoint;
  const RZ p{std::hypot(local.x(), local.y()), local.z()};
  RZ best{0, 0};
  double d = 1e300;
  for (std::size_t s = 0; s + 1 < kFunnel.size(); ++s) {
    const RZ q = closestOnSegment(p, kFunnel[s], kFunnel[s + 1]);
    const double ds = std::hypot(p.r - q.r, p.z - q.z);
    if (ds < d) d = ds, best = q;
  }
  const Vec3 radial = Vec3(local.x(), local.y(), 0) / p.r;
  return {d, (p.r - best.r) / d * radial + (p.z - best.z) / d * Vec3(0, 0, 1)};
}

// A point given in the half-plane at azimuth phi (r, z relative to the wall's point).
Vec3 at(double r, double z, double phi) { return kFunnelPoint + Vec3(r * std::cos(phi), r * std::sin(phi), z); }

}  // namespace

// Points facing each section, inside and outside, and next to both kinks. A concave corner (inside the funnel
// at the upper kink) touches both sections: two contacts, each the exact distance to its own section; a convex
// kink (outside the upper one, inside the lower one) is one contact with the vertex. Tolerance 1e-12: the
// reference is the same arithmetic in a different order, round-off only.
TEST(ReferenceAxisymmetric, FunnelDistanceAndNormalAtEverySectionAndKink) {
  RunPlan plan = scene("ref_funnel", kFunnelWall);
  const Wall& funnel = *plan.simulation->walls()[0];
  struct Probe {
    Vec3 x;
    std::size_t contacts;
    const char* where;
  };
  const double inCone = std::atan2(0.3, 0.2);  // direction of the cone's profile, for offsets along its normal
  const RZ coneMid{0.2, 0.45}, coneInward{-std::sin(inCone), std::cos(inCone)};  // (-0.83, 0.55) towards the axis
  const std::vector<Probe> probes = {
      {at(0.25, 0.8, 0.3), 1, "inside the upper cylinder"},
      {at(0.34, 0.9, 2.0), 1, "outside the upper cylinder"},
      {at(coneMid.r + 0.04 * coneInward.r, coneMid.z + 0.04 * coneInward.z, 1.0), 1, "inside the cone"},
      {at(coneMid.r - 0.03 * coneInward.r, coneMid.z - 0.03 * coneInward.z, 4.0), 1, "outside the cone"},
      {at(0.06, 0.1, 5.5), 1, "inside the lower cylinder"},
      {at(0.33, 0.59, 0.7), 1, "outside the upper kink (convex: the vertex)"},
      {at(0.07, 0.31, 2.5), 1, "inside the lower kink (convex: the vertex)"},
      {at(0.13, 0.2, 3.3), 1, "outside, below the lower kink (the cone's end vertex out of range)"},
  };
  for (const Probe& probe : probes) {
    SCOPED_TRACE(probe.where);
    const auto [d, n] = funnelReference(probe.x);
    const auto c = contactsOf(funnel, probe.x, 0.06);
    ASSERT_EQ(c.size(), probe.contacts);
    EXPECT_NEAR(c[0].distance, d, 1e-12);
    EXPECT_NEAR((c[0].normal - n).norm(), 0, 1e-12);
  }
  // The concave upper kink from inside: 0.03 from the cylinder, and from the cone by the line distance.
  const Vec3 corner = at(0.27, 0.61, 1.2);
  const auto c = contactsOf(funnel, corner, 0.06);
  ASSERT_EQ(c.size(), 2u);
  const double toCone = std::abs(-(0.27 - 0.3) * std::sin(inCone) + (0.61 - 0.6) * std::cos(inCone));  // line distance, 0.0305
  std::vector<double> distances = {c[0].distance, c[1].distance};
  std::sort(distances.begin(), distances.end());
  EXPECT_NEAR(distances[0], std::min(0.03, toCone), 1e-12);
  EXPECT_NEAR(distances[1], std::max(0.03, toCone), 1e-12);
  EXPECT_NEAR(distances[0], funnelReference(corner).first, 1e-12);
}

// A frictionless sphere pressed onto the cone section by gravity along the cone's inward normal n (a sphere on
// the cone under vertical gravity would slide to the axis): at rest the wall pushes with m g along n exactly
// (Newton), the single contact's normal is n, the sphere does not slide along the surface and overlaps by
// m g / kn (the linear spring). The dashpot (0.7 of critical, e = 0.05) has damped the start-up transient
// by exp(-0.7 * 2 pi * 30), about 1e-57, after 30 contact times: tolerances 1e-9 are round-off with margin.
TEST(ReferenceAxisymmetric, SpherePressedIntoTheConeBalancesItsWeightAlongTheAnalyticNormal) {
  const double R = 0.01, rho = 1000, m = rho * 4.0 / 3.0 * std::numbers::pi * R * R * R, g = 9.81, kn = 1e3;
  const double inCone = std::atan2(0.3, 0.2);
  const RZ n2{-std::sin(inCone), std::cos(inCone)};  // inward normal of the cone in (r, z)
  const double phi = 0.6;
  const Vec3 er(std::cos(phi), std::sin(phi), 0);
  const Vec3 n = n2.r * er + n2.z * Vec3(0, 0, 1);
  const Vec3 x0 = at(0.2 + R * n2.r, 0.45 + R * n2.z, phi);  // touching the cone at its middle
  // Critical damping 2 sqrt(kn m) times 0.7: an underdamped contact that settles in a few periods.
  const double gn = 0.7 * 2 * std::sqrt(kn * m);
  char buffer[640];
  std::snprintf(buffer, sizeof buffer,
                "{type: particle, species: s, radius: %.17g, position: [%.17g, %.17g, %.17g]}", R, x0.x(), x0.y(), x0.z());
  char gravity[200];
  std::snprintf(gravity, sizeof gravity, ", gravity: [%.17g, %.17g, %.17g]", -g * n.x(), -g * n.y(), -g * n.z());
  RunPlan plan = scene("ref_cone_rest", kFunnelWall, gravity, buffer,
                       "{normal: {type: linear_spring_dashpot, stiffness: 1000, damping: " + std::to_string(gn) + "}}");
  Simulation& s = *plan.simulation;
  const Vec3 gvec = s.settings().gravity;
  ASSERT_LT((gvec + g * n).norm(), 1e-14);
  const double period = 2 * std::numbers::pi * std::sqrt(m / kn);
  const int steps = static_cast<int>(30 * period / s.settings().timeStep);
  s.recordContacts(true);
  for (int k = 0; k < steps; ++k) s.step();
  const Wall& funnel = *s.walls()[0];
  // The force on the particle is minus the force on the wall.
  const Vec3 onParticle = -funnel.force;
  EXPECT_NEAR(onParticle.dot(n), m * gvec.norm(), 1e-9 * m * g);
  EXPECT_NEAR((onParticle - onParticle.dot(n) * n).norm(), 0, 1e-9 * m * g);
  ASSERT_EQ(s.contactRecords().size(), 1u);
  EXPECT_NEAR((-s.contactRecords()[0].normal - n).norm(), 0, 1e-9);
  const Vec3 x = s.particles().position[0];
  const auto [d, nRef] = funnelReference(x);
  EXPECT_NEAR(R - d, m * gvec.norm() / kn, 1e-9 * R);
  EXPECT_NEAR((nRef - n).norm(), 0, 1e-9);
  // No slide along the generator or round the axis: the sphere stays where it touched, to the overlap.
  EXPECT_LT((x - x0 + (R - d) * n).norm(), 1e-9);
}

// ---------------------------------------------------------------------------------------------------------------
// Mesh walls from binary STL files written here byte by byte (80-byte header, uint32 count, per triangle 12
// little-endian float32: normal, 3 vertices, then a uint16), so that the reader, not only the contact, is tested.
namespace {

using Tri = std::array<Vec3, 3>;

std::string binaryStl(const std::vector<Tri>& triangles) {
  std::string bytes(80, ' ');
  const auto put = [&](const void* p, std::size_t n) { bytes.append(static_cast<const char*>(p), n); };
  const auto count = static_cast<std::uint32_t>(triangles.size());
  put(&count, 4);
  for (const Tri& t : triangles) {
    const Vec3 normal = (t[1] - t[0]).cross(t[2] - t[0]).normalized();
    for (const Vec3* v : {&normal, &t[0], &t[1], &t[2]})
      for (int a = 0; a < 3; ++a) {
        const auto f = static_cast<float>((*v)[a]);
        put(&f, 4);
      }
    const std::uint16_t attribute = 0;
    put(&attribute, 2);
  }
  return bytes;
}

// Quad (a, b, c, d) as triangles (a, b, c) and (a, c, d): its diagonal is a-c.
void quad(std::vector<Tri>& out, const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  out.push_back({a, b, c});
  out.push_back({a, c, d});
}

// The box [lo, hi] in millimetres, read with scale 0.001: 12 triangles, a closed surface.
const Vec3 kLo(-0.1, -0.05, -0.02), kHi(0.1, 0.15, 0.06);  // metres
std::vector<Tri> boxInMillimetres() {
  const Vec3 l = 1000 * kLo, h = 1000 * kHi;  // whole millimetres: exact in float32
  const auto v = [&](int i, int j, int k) { return Vec3(i ? h.x() : l.x(), j ? h.y() : l.y(), k ? h.z() : l.z()); };
  std::vector<Tri> t;
  quad(t, v(0, 0, 0), v(0, 1, 0), v(1, 1, 0), v(1, 0, 0));  // z = lo
  quad(t, v(0, 0, 1), v(1, 0, 1), v(1, 1, 1), v(0, 1, 1));  // z = hi
  quad(t, v(0, 0, 0), v(1, 0, 0), v(1, 0, 1), v(0, 0, 1));  // y = lo
  quad(t, v(0, 1, 0), v(0, 1, 1), v(1, 1, 1), v(1, 1, 0));  // y = hi
  quad(t, v(0, 0, 0), v(0, 0, 1), v(0, 1, 1), v(0, 1, 0));  // x = lo
  quad(t, v(1, 0, 0), v(1, 1, 0), v(1, 1, 1), v(1, 0, 1));  // x = hi
  return t;
}

// The reference contacts of a point with the surface of the box [lo, hi]: outside, the one closest point
// (clamp to the box); inside, one contact per face closer than `range` (a sphere in a corner touches each).
std::vector<std::pair<double, Vec3>> boxReference(const Vec3& x, double range) {
  std::vector<std::pair<double, Vec3>> out;
  const Vec3 q = x.cwiseMax(kLo).cwiseMin(kHi);
  if (q != x) {
    out.push_back({(x - q).norm(), (x - q).normalized()});
    return out;
  }
  for (int a = 0; a < 3; ++a) {
    if (x[a] - kLo[a] < range) out.push_back({x[a] - kLo[a], Vec3::Unit(a)});
    if (kHi[a] - x[a] < range) out.push_back({kHi[a] - x[a], -Vec3::Unit(a)});
  }
  return out;
}

// Each reference contact must be matched by exactly one of the code's contacts, and none may be left over.
void expectSameContacts(std::vector<WallContact> got, std::vector<std::pair<double, Vec3>> want, double tolerance) {
  ASSERT_EQ(got.size(), want.size());
  for (const auto& [d, n] : want) {
    const auto match = std::find_if(got.begin(), got.end(), [&](const WallContact& c) {
      return std::abs(c.distance - d) < tolerance && (c.normal - n).norm() < tolerance;
    });
    EXPECT_NE(match, got.end()) << "no contact at distance " << d << " with normal " << n.transpose();
    if (match != got.end()) got.erase(match);
  }
}

const std::string kBoxWall = "{type: mesh, species: s, file: box.stl, scale: 0.001}";

// Sample points facing a face, an edge and a corner from outside, a face and an edge from inside. The inside
// points are kept far enough from the diagonals of their faces that no neighbouring triangle of the same face
// comes within range (see the disabled tests below for what happens nearer).
const std::vector<Vec3> kBoxProbes = {
    {0.03, 0.02, 0.07},     // above the top face
    {0.108, 0.02, 0.066},   // beyond the edge x = hi, z = hi
    {0.106, 0.156, -0.026}, // beyond a corner
    {0.06, 0.14, 0.0},      // inside, near y = hi only
    {0.09, 0.1, -0.01},     // inside the edge x = hi, z = lo: two faces
};

}  // namespace

// Reference: the Euclidean distance to an axis-aligned box (clamping) and to its faces. Tolerance 1e-12: the
// vertices are whole millimetres (exact in float32) times 0.001, so the geometry is exact to round-off; a
// missed `scale` puts every distance off by metres.
TEST(ReferenceMesh, BinaryStlBoxWithScaleMatchesTheExactBox) {
  RunPlan plan = scene("ref_box", kBoxWall, "", "{type: particle, species: s, radius: 0.01, position: [0.9, 0.9, 0.9]}",
                       "{normal: {type: linear_spring_dashpot, stiffness: 100}}", {{"box.stl", binaryStl(boxInMillimetres())}});
  const Wall& box = *plan.simulation->walls()[0];
  for (const Vec3& x : kBoxProbes) {
    SCOPED_TRACE(::testing::Message() << "at " << x.transpose());
    expectSameContacts(contactsOf(box, x, 0.015), boxReference(x, 0.015), 1e-12);
  }
  EXPECT_TRUE(contactsOf(box, Vec3(0.0, 0.05, 0.02), 0.015).empty());  // the centre: 0.04 from every face
  EXPECT_TRUE(contactsOf(box, Vec3(0.12, 0.17, 0.08), 0.015).empty());  // 0.035 beyond the corner
}

// Found by this test (issue 11), fixed in TriangleWall: a face split into triangles must act as one face. A point
// 0.01 inside the face y = hi projects into one triangle, and the other triangle of that face has its closest point
// on the shared diagonal (0.0074 away in plan, 0.0124 in all): that point lies on the nearer triangle, so it is no
// second contact (a sphere of radius 0.0124 or more there was pushed twice by one plane).
TEST(ReferenceMesh, PointNearADiagonalTouchesTheFaceOnce) {
  RunPlan plan = scene("ref_box_diagonal", kBoxWall, "", "{type: particle, species: s, radius: 0.01, position: [0.9, 0.9, 0.9]}",
                       "{normal: {type: linear_spring_dashpot, stiffness: 100}}", {{"box.stl", binaryStl(boxInMillimetres())}});
  const Wall& box = *plan.simulation->walls()[0];
  for (const Vec3& x : {Vec3(-0.03, 0.14, 0.0), Vec3(-0.09, 0.14, 0.05) /* an inside corner: three faces */}) {
    SCOPED_TRACE(::testing::Message() << "at " << x.transpose());
    expectSameContacts(contactsOf(box, x, 0.015), boxReference(x, 0.015), 1e-12);
  }
}

// The same box moving: its reference point (the box centre c0) translates with v = (0.2 t, 0, 0), so
// c(t) = c0 + (0.1 t^2, 0, 0), and the box turns about z at 1.5 rad/s, theta = 1.5 t. A world point x is at
// Rz(-theta) (x - c(t)) + c0 in the box's own frame; the reference contacts are those of the box there, their
// normals turned by Rz(theta). Tolerance 1e-10: 20000 midpoint steps integrate the linear velocity and the
// constant rotation exactly, leaving round-off (about 1e-16 per step, accumulated).
TEST(ReferenceMesh, MovingBoxContactsFollowTheAnalyticMotion) {
  const Vec3 c0 = 0.5 * (kLo + kHi);
  RunPlan plan = scene("ref_box_moving",
                       "{type: mesh, species: s, file: box.stl, scale: 0.001, rotation_centre: [0, 0.05, 0.02], "
                       "velocity: [\"0.2*t\", 0, 0], angular_velocity: [0, 0, 1.5]}",
                       "", "{type: particle, species: s, radius: 0.01, position: [0.9, 0.9, 0.9]}",
                       "{normal: {type: linear_spring_dashpot, stiffness: 100}}", {{"box.stl", binaryStl(boxInMillimetres())}});
  Simulation& s = *plan.simulation;
  for (int k = 0; k < 20000; ++k) s.step();
  const double t = s.time(), theta = 1.5 * t;
  ASSERT_NEAR(t, 0.2, 1e-12);
  const Eigen::Matrix3d turn = Eigen::AngleAxisd(theta, Vec3::UnitZ()).toRotationMatrix();
  const Vec3 c = c0 + Vec3(0.1 * t * t, 0, 0);
  const Wall& box = *s.walls()[0];
  for (const Vec3& body : kBoxProbes) {
    const Vec3 x = c + turn * (body - c0);  // the probe carried along with the box
    SCOPED_TRACE(::testing::Message() << "body point " << body.transpose());
    auto want = boxReference(body, 0.015);
    for (auto& [d, n] : want) n = turn * n;
    expectSameContacts(contactsOf(box, x, 0.015), want, 1e-10);
    // The surface velocity the contacts use: v(t) + w x (x - c(t)).
    const Vec3 v = Vec3(0.2 * t, 0, 0) + Vec3(0, 0, 1.5).cross(x - c);
    EXPECT_NEAR((box.velocityAt(x) - v).norm(), 0, 1e-10);
  }
}

// A sphere sliding, then rolling, across a flat rectangle of 100 triangles (10 x 5 squares of 2 cm, each split
// along a diagonal) under gravity, with Coulomb friction: the load is constant, so the normal force must stay
// m g (vertical equilibrium, Newton) wherever the sphere is, above a face, an edge or a vertex. It starts at
// rest vertically at the equilibrium overlap m g / kn = 1e-3 R, so away from edges N - m g is round-off.
// An edge or vertex contact counted besides the face contact adds up to kn * overlap = m g (+100%), and the
// extra contact exists whenever the centre is within sqrt(2 R overlap) = 0.22 mm of an edge in plan view, which
// the sphere crosses in about 60 steps at every edge: a tolerance of 1e-3 m g catches any such double count
// while leaving three orders of magnitude to the round-off.
// Before the fix in TriangleWall the normal force reached 2.8 m g (0.0146 N against m g = 0.0051 N) near the grid
// line x = 0.02, and 1716 of 20000 steps had two or more contacts with the flat plate.
TEST(ReferenceMesh, SphereSlidingAcrossTriangleEdgesKeepsItsWeightAsNormalForce) {
  std::vector<Tri> plate;
  for (int i = 0; i < 10; ++i)
    for (int j = 0; j < 5; ++j) {
      const double x = 0.02 * i, y = -0.05 + 0.02 * j, h = 0.02;
      quad(plate, Vec3(x, y, 0), Vec3(x + h, y, 0), Vec3(x + h, y + h, 0), Vec3(x, y + h, 0));
    }
  const double R = 0.005, m = 1000 * 4.0 / 3.0 * std::numbers::pi * R * R * R, g = 9.81;
  const double kn = m * g / (1e-3 * R);  // equilibrium overlap 1e-3 R
  const double gn = 0.5 * 2 * std::sqrt(kn * m);
  char particle[300], law[300];
  std::snprintf(particle, sizeof particle,
                "{type: particle, species: s, radius: %.17g, position: [0.011, 0.003, %.17g], velocity: [0.5, 0.2, 0]}",
                R, R - m * g / kn);
  std::snprintf(law, sizeof law,
                "{normal: {type: linear_spring_dashpot, stiffness: %.17g, damping: %.17g}, "
                "tangential: {type: linear_coulomb, stiffness: %.17g, friction: 0.3}}",
                kn, gn, 2.0 / 7.0 * kn);
  RunPlan plan = scene("ref_plate", "{type: mesh, species: s, file: plate.stl}", ", gravity: [0, 0, -9.81]", particle,
                       law, {{"plate.stl", binaryStl(plate)}});
  Simulation& s = *plan.simulation;
  ASSERT_EQ(dynamic_cast<const TriangleWall*>(s.walls()[0].get())->triangleCount(), 100u);
  double worst = 0, worstX = 0, worstY = 0;
  int multiple = 0;
  for (int k = 0; k < 20000; ++k) {  // 0.2 s: about 8 cm, over 4 grid lines in x, 2 in y and 6 diagonals
    s.step();
    const double n = -s.walls()[0]->force.z();
    if (std::abs(n - m * g) > worst) worst = std::abs(n - m * g), worstX = s.particles().position[0].x(),
                                     worstY = s.particles().position[0].y();
    multiple += s.contactCount() > 1;
  }
  const Vec3 x = s.particles().position[0];
  ASSERT_GT(x.x(), 0.07) << "the sphere must have crossed several edges";
  ASSERT_LT(x.y(), 0.05);
  EXPECT_LT(worst, 1e-3 * m * g) << "largest deviation at (" << worstX << ", " << worstY << ")";
  EXPECT_EQ(multiple, 0) << "steps with more than one contact";
}
