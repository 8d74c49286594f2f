// Walls against their geometry: distance, normal and contact point; motion (translation and rotation).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <random>
#include <numbers>

#include "../integration/case_helpers.hpp"
#include "walls/plane_wall.hpp"
#include "walls/triangle_wall.hpp"

using namespace dpm;
using test::contactsOf;

namespace {
WallMotion spinning(const std::string& wz) {
  std::string error;
  return {TimeVector(), TimeVector({TimeFunction(0.0), TimeFunction(0.0), *TimeFunction::parse(wz, &error)})};
}
}  // namespace

TEST(PlaneWall, DistanceAndNormal) {
  const PlaneWall wall(0, Vec3(0, 0, 1), Vec3(0, 0, 2));  // the normal is normalised
  const auto c = contactsOf(wall, Vec3(5, -3, 1.25), 0.5);
  ASSERT_EQ(c.size(), 1u);
  EXPECT_DOUBLE_EQ(c[0].distance, 0.25);
  EXPECT_EQ(c[0].normal, Vec3(0, 0, 1));
  EXPECT_TRUE(contactsOf(wall, Vec3(0, 0, 2), 0.5).empty());  // out of range: no contact possible
}

TEST(PlaneWall, InclinedPlane) {
  const PlaneWall wall(0, Vec3(1, 0, 0), Vec3(1, 1, 0));
  const auto c = contactsOf(wall, Vec3(2, 1, 7), 10);
  ASSERT_EQ(c.size(), 1u);
  EXPECT_NEAR(c[0].distance, std::sqrt(2.0), 1e-15);
  EXPECT_NEAR((c[0].normal - Vec3(1, 1, 0).normalized()).norm(), 0, 1e-15);
}

TEST(PlaneWall, TranslatesWithItsVelocityExpression) {
  std::string error;
  PlaneWall wall(0, Vec3::Zero(), Vec3(0, 0, 1),
                 {TimeVector({TimeFunction(0.0), TimeFunction(0.0), *TimeFunction::parse("2*t", &error)}), TimeVector()});
  // z(t) = t^2; the midpoint rule integrates a linear velocity exactly.
  for (int k = 0; k < 10; ++k) wall.advance(0.1 * k, 0.1);
  EXPECT_NEAR(wall.point().z(), 1.0, 1e-12);
  EXPECT_NEAR(wall.velocityAt(Vec3::Zero()).z(), 2.0, 1e-12);
}

TEST(PlaneWall, RotatesAboutItsReferencePoint) {
  // A quarter turn about z turns the normal from +x to +y.
  PlaneWall wall(0, Vec3(1, 1, 0), Vec3(1, 0, 0), spinning("pi/2"));
  for (int k = 0; k < 100; ++k) wall.advance(0.01 * k, 0.01);
  EXPECT_NEAR((wall.normal() - Vec3(0, 1, 0)).norm(), 0, 1e-12);
  EXPECT_NEAR((wall.point() - Vec3(1, 1, 0)).norm(), 0, 1e-15);
  // The material velocity is w x (x - reference).
  EXPECT_NEAR((wall.velocityAt(Vec3(2, 1, 0)) - Vec3(0, std::numbers::pi / 2, 0)).norm(), 0, 1e-12);
  const auto c = contactsOf(wall, Vec3(1, 1.5, 0), 1);
  ASSERT_EQ(c.size(), 1u);
  EXPECT_NEAR(c[0].distance, 0.5, 1e-12);
}

TEST(PlaneWall, SurfaceIsTheCutThroughTheViewBox) {
  const PlaneWall wall(0, Vec3(0, 0, 0.5), Vec3(0, 0, 1));
  const SurfaceMesh mesh = wall.surface(Box{Vec3(0, 0, 0), Vec3(1, 2, 1)});
  ASSERT_EQ(mesh.points.size(), 4u);
  for (const auto& p : mesh.points) EXPECT_DOUBLE_EQ(p.z(), 0.5);
  ASSERT_EQ(mesh.polygons.size(), 1u);
  EXPECT_EQ(mesh.polygons[0].size(), 4u);
}

TEST(PlaneWall, WallOnAFaceOfTheViewIsThatFace) {
  const PlaneWall wall(0, Vec3(0, 0, 0), Vec3(1, 0, 0));
  const SurfaceMesh mesh = wall.surface(Box{Vec3(0, 0, 0), Vec3(1, 2, 3)});
  ASSERT_EQ(mesh.points.size(), 4u);
  for (const auto& p : mesh.points) {
    EXPECT_DOUBLE_EQ(p.x(), 0);
    EXPECT_TRUE(p.y() == 0 || p.y() == 2);
    EXPECT_TRUE(p.z() == 0 || p.z() == 3);
  }
}

namespace {
// A case with one wall, built through the registry, so that the spec and factory are tested too.
RunPlan withWall(const std::string& name, const std::string& wall, const std::string& extraFile = "",
                 const std::string& extraText = "", const std::string& particleAt = "[0.5, 0.5, 0.5]") {
  // The mesh file is read while building, so the folder may go when this returns.
  const test::ScratchFolder scratch(name);
  const auto& dir = scratch.path();
  if (!extraFile.empty()) std::ofstream(dir / extraFile) << extraText;
  const std::string yaml = "simulation: {end_time: 1, time_step: 1e-6, domain: {min: [-1, -1, -1], max: [1, 1, 1]}}\n"
                           "species: [{name: s, density: 1000}]\n"
                           "contact_laws: [{normal: {type: linear_spring_dashpot, stiffness: 100}}]\n"
                           "particles: [{type: particle, species: s, radius: 0.01, position: " + particleAt + "}]\n"
                           "walls: [" + wall + "]\n";
  std::ofstream(dir / (name + ".yaml")) << yaml;
  return buildRun(loadCase((dir / (name + ".yaml")).string()));
}
}  // namespace

TEST(CylinderWall, InsideAndOutside) {
  RunPlan inside = withWall("cyl_in", "{type: cylinder, species: s, point: [0, 0, 0], axis: [0, 0, 2], radius: 0.8}");
  const Wall& drum = *inside.simulation->walls()[0];
  auto c = contactsOf(drum, Vec3(0.6, 0, 0.3), 0.5);
  ASSERT_EQ(c.size(), 1u);
  EXPECT_NEAR(c[0].distance, 0.2, 1e-15);
  EXPECT_NEAR((c[0].normal - Vec3(-1, 0, 0)).norm(), 0, 1e-15);  // towards the axis
  RunPlan outside = withWall("cyl_out", "{type: cylinder, species: s, point: [0, 0, 0], axis: [0, 0, 1], radius: 0.1, "
                                        "particles: outside}");
  c = contactsOf(*outside.simulation->walls()[0], Vec3(0, 0.3, 0), 0.5);
  ASSERT_EQ(c.size(), 1u);
  EXPECT_NEAR(c[0].distance, 0.2, 1e-15);
  EXPECT_NEAR((c[0].normal - Vec3(0, 1, 0)).norm(), 0, 1e-15);
}

TEST(CylinderWall, RotatingDrumMovesItsSurface) {
  RunPlan plan = withWall("drum", "{type: cylinder, species: s, point: [0, 0, 0], axis: [0, 0, 1], radius: 0.8, "
                                  "angular_velocity: [0, 0, \"2*pi\"]}");
  const Wall& drum = *plan.simulation->walls()[0];
  EXPECT_NEAR((drum.velocityAt(Vec3(0.8, 0, 0)) - Vec3(0, 2 * std::numbers::pi * 0.8, 0)).norm(), 0, 1e-12);
}

TEST(MeshWall, ClosestPointsOnFaceEdgeAndVertexOfAnStl) {
  // Two triangles forming the unit square in z = 0.
  const std::string stl = "solid square\n"
                          " facet normal 0 0 1\n  outer loop\n   vertex 0 0 0\n   vertex 1 0 0\n   vertex 1 1 0\n"
                          "  endloop\n endfacet\n"
                          " facet normal 0 0 1\n  outer loop\n   vertex 0 0 0\n   vertex 1 1 0\n   vertex 0 1 0\n"
                          "  endloop\n endfacet\nendsolid square\n";
  RunPlan plan = withWall("mesh", "{type: mesh, species: s, file: square.stl}", "square.stl", stl);
  const Wall& mesh = *plan.simulation->walls()[0];
  auto c = contactsOf(mesh, Vec3(0.7, 0.2, 0.05), 0.1);  // above a face
  ASSERT_EQ(c.size(), 1u);
  EXPECT_NEAR(c[0].distance, 0.05, 1e-15);
  EXPECT_NEAR((c[0].normal - Vec3(0, 0, 1)).norm(), 0, 1e-15);
  c = contactsOf(mesh, Vec3(0.5, 0.5, -0.05), 0.1);  // below the shared diagonal: one contact, not two
  ASSERT_EQ(c.size(), 1u);
  EXPECT_NEAR((c[0].normal - Vec3(0, 0, -1)).norm(), 0, 1e-12);
  c = contactsOf(mesh, Vec3(1.03, 1.04, 0), 0.1);  // beyond a corner: the vertex (1, 1, 0), once
  ASSERT_EQ(c.size(), 1u);
  EXPECT_NEAR(c[0].distance, 0.05, 1e-12);
  c = contactsOf(mesh, Vec3(0.5, -0.03, 0.04), 0.1);  // beside an edge
  ASSERT_EQ(c.size(), 1u);
  EXPECT_NEAR(c[0].distance, 0.05, 1e-12);
  EXPECT_TRUE(contactsOf(mesh, Vec3(0.5, 0.5, 0.2), 0.1).empty());
}

TEST(MeshWall, MissingFileIsACaseError) {
  try {
    withWall("mesh_missing", "{type: mesh, species: s, file: nowhere.stl}");
    FAIL() << "a missing mesh file must be refused";
  } catch (const CaseError& e) {
    EXPECT_NE(std::string(e.what()).find("cannot open the mesh file"), std::string::npos) << e.what();
  }
}

TEST(PolygonWall, FiniteSquareTouchedFromBothSidesAndAtItsEdge) {
  RunPlan plan = withWall("polygon", "{type: polygon, species: s, corners: [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]]}");
  const Wall& plate = *plan.simulation->walls()[0];
  auto c = contactsOf(plate, Vec3(0.5, 0.5, -0.02), 0.05);
  ASSERT_EQ(c.size(), 1u);  // the diagonal of the fan is shared: one contact
  EXPECT_NEAR(c[0].distance, 0.02, 1e-15);
  EXPECT_NEAR((c[0].normal - Vec3(0, 0, -1)).norm(), 0, 1e-12);
  c = contactsOf(plate, Vec3(1.03, 0.5, 0.04), 0.1);  // beyond the edge x = 1
  ASSERT_EQ(c.size(), 1u);
  EXPECT_NEAR(c[0].distance, 0.05, 1e-12);
  EXPECT_TRUE(contactsOf(plate, Vec3(1.2, 0.5, 0.0), 0.1).empty());  // off the plate: no contact
}

TEST(AxisymmetricWall, ConeDistanceAndNormal) {
  // A cone narrowing from radius 0.5 at z = 1 to 0 at z = 0 (half angle 26.57 deg).
  RunPlan plan = withWall("cone", "{type: axisymmetric, species: s, point: [0, 0, 0], axis: [0, 0, 1], "
                                  "radii: [0, 0.5], heights: [0, 1]}");
  const Wall& cone = *plan.simulation->walls()[0];
  const Vec3 x(0.0, 0.3, 0.4);  // inside the cone, near the surface
  const Vec3 along = Vec3(0, 0.5, 1).normalized();  // profile direction in the (y, z) half-plane
  const Vec3 inward(0, along.z(), -along.y());       // normal to the profile, towards the axis side
  const double expected = std::abs((x - Vec3::Zero()).dot(inward));
  auto c = contactsOf(cone, x, 0.2);
  ASSERT_EQ(c.size(), 1u);
  EXPECT_NEAR(c[0].distance, expected, 1e-12);
  EXPECT_NEAR((c[0].normal - (x.dot(inward) > 0 ? inward : Vec3(-inward))).norm(), 0, 1e-12);
  // Rotational symmetry: the same distance at another azimuth.
  c = contactsOf(cone, Vec3(0.3, 0, 0.4), 0.2);
  ASSERT_EQ(c.size(), 1u);
  EXPECT_NEAR(c[0].distance, expected, 1e-12);
}

TEST(IntersectionWall, UnitCubeFaceEdgeAndCorner) {
  RunPlan plan = withWall("cube", "{type: intersection, species: s, faces: ["
                                  "{point: [0, 0, 0], normal: [-1, 0, 0]}, {point: [1, 0, 0], normal: [1, 0, 0]},"
                                  "{point: [0, 0, 0], normal: [0, -1, 0]}, {point: [0, 1, 0], normal: [0, 1, 0]},"
                                  "{point: [0, 0, 0], normal: [0, 0, -1]}, {point: [0, 0, 1], normal: [0, 0, 1]}]}",
                          "", "", "[-0.5, -0.5, -0.5]");
  const Wall& cube = *plan.simulation->walls()[0];
  auto c = contactsOf(cube, Vec3(0.5, 0.5, 1.1), 0.2);  // above the top face
  ASSERT_EQ(c.size(), 1u);
  EXPECT_NEAR(c[0].distance, 0.1, 1e-12);
  EXPECT_NEAR((c[0].normal - Vec3(0, 0, 1)).norm(), 0, 1e-12);
  c = contactsOf(cube, Vec3(1.1, 0.5, 1.1), 0.2);  // beside the edge x = 1, z = 1: Euclidean distance
  ASSERT_EQ(c.size(), 1u);
  EXPECT_NEAR(c[0].distance, 0.1 * std::sqrt(2.0), 1e-12);
  EXPECT_NEAR((c[0].normal - Vec3(1, 0, 1).normalized()).norm(), 0, 1e-12);
  c = contactsOf(cube, Vec3(1.1, 1.1, 1.1), 0.2);  // beyond the corner
  ASSERT_EQ(c.size(), 1u);
  EXPECT_NEAR(c[0].distance, 0.1 * std::sqrt(3.0), 1e-12);
  EXPECT_TRUE(contactsOf(cube, Vec3(1.15, 1.15, 1.15), 0.2).empty());  // within 0.2 of each plane, not of the cube
  EXPECT_EQ(cube.surface(Box{Vec3(-1, -1, -1), Vec3(2, 2, 2)}).polygons.size(), 6u);
}

// The same distances for a tilted unit cube 10 km from the origin: the faces' intersection points then carry
// round-off of ~1e-12 m, which the inside test must tolerate (its tolerance scales with the coordinates).
namespace {
// One contact at `distance` along `normal` (unit) from the wall, to 1e-9 (10 km x a few ulps, far above).
void expectOneContact(const Wall& wall, const Vec3& x, double distance, const Vec3& normal) {
  const auto c = contactsOf(wall, x, 0.2);
  ASSERT_EQ(c.size(), 1u) << "at " << x.transpose();
  EXPECT_NEAR(c[0].distance, distance, 1e-9) << "at " << x.transpose();
  EXPECT_LT((c[0].normal - normal).norm(), 1e-9) << "at " << x.transpose();
}
}  // namespace

TEST(IntersectionWall, TiltedCubeFarFromTheOriginFaceEdgeAndCorner) {
  const Eigen::Matrix3d R = Eigen::AngleAxisd(0.3, Vec3(1, 1, 1).normalized()).toRotationMatrix();
  const Vec3 centre(1e4, 5e3, 8e3);
  std::string faces;
  char buffer[300];
  for (int axis = 0; axis < 3; ++axis)
    for (double side : {-1.0, 1.0}) {
      const Vec3 n = side * R.col(axis), point = centre + 0.5 * n;
      std::snprintf(buffer, sizeof buffer, "%s{point: [%.17g, %.17g, %.17g], normal: [%.17g, %.17g, %.17g]}",
                    faces.empty() ? "" : ", ", point.x(), point.y(), point.z(), n.x(), n.y(), n.z());
      faces += buffer;
    }
  RunPlan plan = withWall("far_cube", "{type: intersection, species: s, faces: [" + faces + "]}", "", "", "[-0.5, -0.5, -0.5]");
  const Wall& cube = *plan.simulation->walls()[0];
  // Points in the cube's body frame (centre at 0, half-side 0.5), 0.1 beyond a face, an edge or a corner.
  std::vector<Vec3> beyond = {{0, 0, 0.6}};
  for (double a : {-0.6, 0.6})
    for (double b : {-0.6, 0.6}) {
      beyond.push_back({a, b, 0}), beyond.push_back({a, 0, b}), beyond.push_back({0, a, b});
      beyond.push_back({a, b, -0.6}), beyond.push_back({a, b, 0.6});
    }
  for (const Vec3& local : beyond) {
    const Vec3 outside = (local.array().abs() > 0.5).cast<double>() * local.array().sign();  // which faces
    expectOneContact(cube, centre + R * local, 0.1 * outside.norm(), R * outside.normalized());
  }
}

// Surfaces drawn for ParaView, against exact areas: a polygon's area from Newell's formula (half the norm of
// the sum of p_k x p_k+1, exact for a planar polygon), every index checked first.
namespace {
double surfaceArea(const SurfaceMesh& mesh) {
  double area = 0;
  for (const auto& polygon : mesh.polygons) {
    Vec3 sum = Vec3::Zero();
    for (std::size_t k = 0; k < polygon.size(); ++k) {
      const int a = polygon[k], b = polygon[(k + 1) % polygon.size()], n = static_cast<int>(mesh.points.size());
      const bool indicesValid = a >= 0 && a < n && b >= 0 && b < n;
      EXPECT_TRUE(indicesValid) << "polygon index " << a << " or " << b << " of " << n << " points";
      if (!indicesValid) return -1;
      sum += mesh.points[static_cast<std::size_t>(a)].cross(mesh.points[static_cast<std::size_t>(b)]);
    }
    area += 0.5 * sum.norm();
  }
  return area;
}
}  // namespace

// A plane z = 0.5 through a 1 x 2 x 1 view: the 1 x 2 rectangle. A tilted plane x + z = 0.8 through the unit
// cube: a 0.8 sqrt(2) x 1 rectangle whose corners cut the cube's edges inside (not at their ends), every point
// on the plane.
TEST(PlaneWall, SurfaceCutHasTheAreaOfTheSection) {
  EXPECT_NEAR(surfaceArea(PlaneWall(0, Vec3(0, 0, 0.5), Vec3(0, 0, 1)).surface(Box{Vec3(0, 0, 0), Vec3(1, 2, 1)})), 2, 1e-12);
  const Vec3 n = Vec3(1, 0, 1).normalized();
  const SurfaceMesh tilted = PlaneWall(0, Vec3(0.4, 0, 0.4), n).surface(Box{Vec3(0, 0, 0), Vec3(1, 1, 1)});
  for (const auto& p : tilted.points) EXPECT_NEAR(n.dot(p - Vec3(0.4, 0, 0.4)), 0, 1e-12) << p.transpose();
  EXPECT_NEAR(surfaceArea(tilted), 0.8 * std::sqrt(2.0), 1e-12);
}

// 48 flat strips round the axis, as long as the view's diagonal: 48 x (2 R sin(pi/48)) x length.
TEST(CylinderWall, SurfaceHasTheAreaOfTheInscribedPrism) {
  RunPlan plan = withWall("cyl_surface", "{type: cylinder, species: s, point: [0, 0, 0], axis: [0, 0, 1], radius: 0.8}");
  const Box view{Vec3(-1, -1, -1), Vec3(1, 1, 1)};
  const SurfaceMesh mesh = plan.simulation->walls()[0]->surface(view);
  for (const auto& p : mesh.points) EXPECT_NEAR(std::hypot(p.x(), p.y()), 0.8, 1e-12);
  EXPECT_NEAR(surfaceArea(mesh), 48 * 2 * 0.8 * std::sin(std::numbers::pi / 48) * view.size().norm(), 1e-12);
}

// A frustum from radius 0.2 at height 0 to 0.6 at height 0.5, 48 isosceles trapezoids: parallel sides
// 2 r sin(pi/48), their distance sqrt(((r2 - r1) cos(pi/48))^2 + h^2).
TEST(AxisymmetricWall, SurfaceHasTheAreaOfTheInscribedFrustum) {
  RunPlan plan = withWall("axi_surface", "{type: axisymmetric, species: s, point: [0, 0, -0.5], axis: [0, 0, 1], "
                                         "radii: [0.2, 0.6, 0.6], heights: [0, 0.5, 0.8]}");
  const SurfaceMesh mesh = plan.simulation->walls()[0]->surface(Box{Vec3(-1, -1, -1), Vec3(1, 1, 1)});
  const double s = std::sin(std::numbers::pi / 48), c = std::cos(std::numbers::pi / 48);
  const double cone = 48 * (0.2 + 0.6) * s * std::hypot((0.6 - 0.2) * c, 0.5), tube = 48 * 2 * 0.6 * s * 0.3;
  EXPECT_EQ(mesh.points.size(), 3u * 48);
  EXPECT_NEAR(surfaceArea(mesh), cone + tube, 1e-12);
}

// The closest point on a triangle (Ericson's Voronoi-region walk) against an independent construction: the
// projection onto the plane when its barycentric coordinates are all >= 0, else the nearest of the three edges'
// clamped projections. Random triangles (acute and obtuse) and points on every side of them.
TEST(TriangleWall, ClosestPointAgreesWithProjectionOrNearestEdge) {
  auto onSegment = [](const Vec3& p, const Vec3& a, const Vec3& b) {
    const double t = std::clamp((p - a).dot(b - a) / (b - a).squaredNorm(), 0.0, 1.0);
    return Vec3(a + t * (b - a));
  };
  auto independent = [&](const Vec3& p, const Triangle& t) {
    const Vec3 n = (t[1] - t[0]).cross(t[2] - t[0]);
    const Vec3 q = p - (p - t[0]).dot(n) / n.squaredNorm() * n;
    // barycentric coordinates of q: signed areas of the sub-triangles over the whole
    const double u = (t[2] - t[1]).cross(q - t[1]).dot(n), v = (t[0] - t[2]).cross(q - t[2]).dot(n),
                 w = (t[1] - t[0]).cross(q - t[0]).dot(n);
    if (u >= 0 && v >= 0 && w >= 0) return q;
    Vec3 best = onSegment(p, t[0], t[1]);
    for (const Vec3& e : {onSegment(p, t[1], t[2]), onSegment(p, t[2], t[0])})
      if ((p - e).squaredNorm() < (p - best).squaredNorm()) best = e;
    return best;
  };
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> unit(-1, 1);
  auto random = [&] { return Vec3(unit(rng), unit(rng), unit(rng)); };
  for (int k = 0; k < 20000; ++k) {
    const Triangle t{random(), random(), random()};
    if ((t[1] - t[0]).cross(t[2] - t[0]).norm() < 1e-3) continue;  // nearly degenerate: ill-conditioned
    const Vec3 p = 2 * random();
    const double expected = (p - independent(p, t)).norm(), got = (p - closestPointOnTriangle(p, t)).norm();
    ASSERT_NEAR(got, expected, 1e-12) << "triangle " << k;
  }
}

// The intersection's drawn surface: the unit cube's six faces, area 6 (each face's corners in cyclic order).
TEST(IntersectionWall, SurfaceOfTheUnitCubeHasAreaSix) {
  RunPlan plan = withWall("cube_area", "{type: intersection, species: s, faces: ["
                                       "{point: [0, 0, 0], normal: [-1, 0, 0]}, {point: [1, 0, 0], normal: [1, 0, 0]},"
                                       "{point: [0, 0, 0], normal: [0, -1, 0]}, {point: [0, 1, 0], normal: [0, 1, 0]},"
                                       "{point: [0, 0, 0], normal: [0, 0, -1]}, {point: [0, 0, 1], normal: [0, 0, 1]}]}",
                          "", "", "[-0.5, -0.5, -0.5]");
  EXPECT_NEAR(surfaceArea(plan.simulation->walls()[0]->surface(Box{Vec3(-1, -1, -1), Vec3(2, 2, 2)})), 6, 1e-12);
}

// Up to 20 faces (the reference): a solid of exactly 20 tangent planes of the unit sphere is accepted.
TEST(IntersectionWall, TwentyFacesAreAccepted) {
  std::string faces;
  char buffer[200];
  for (int k = 0; k < 20; ++k) {  // a Fibonacci sphere of normals
    const double z = 1 - (k + 0.5) / 10.0, r = std::sqrt(1 - z * z), phi = 2.399963229728653 * k;
    std::snprintf(buffer, sizeof buffer, "%s{point: [%.17g, %.17g, %.17g], normal: [%.17g, %.17g, %.17g]}",
                  k ? ", " : "", r * std::cos(phi), r * std::sin(phi), z, r * std::cos(phi), r * std::sin(phi), z);
    faces += buffer;
  }
  RunPlan plan = withWall("twenty_faces", "{type: intersection, species: s, faces: [" + faces + "]}", "", "", "[0.9, 0.9, 0.9]");
  EXPECT_EQ(plan.simulation->walls().size(), 1u);
}
