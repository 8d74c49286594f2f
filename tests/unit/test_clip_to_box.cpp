// Clipping the drawn walls to the domain (io/clip_to_box.hpp): polygons against a box, compared with the
// analytic areas of the cuts.
#include <gtest/gtest.h>

#include <cmath>

#include "io/clip_to_box.hpp"
#include "walls/plane_wall.hpp"

using namespace dpm;

namespace {

const Box kUnitCube{Vec3(0, 0, 0), Vec3(1, 1, 1)};

// Area of a planar polygon (Newell): half the norm of the sum of the corners' cross products.
double area(const std::vector<Vec3>& polygon) {
  Vec3 sum = Vec3::Zero();
  for (std::size_t k = 0; k < polygon.size(); ++k) sum += polygon[k].cross(polygon[(k + 1) % polygon.size()]);
  return 0.5 * sum.norm();
}

double area(const SurfaceMesh& mesh) {
  double total = 0;
  for (const auto& polygon : mesh.polygons) {
    std::vector<Vec3> corners;
    for (int k : polygon) corners.push_back(mesh.points[static_cast<std::size_t>(k)]);
    total += area(corners);
  }
  return total;
}

void expectWithin(const SurfaceMesh& mesh, const Box& box, double tolerance) {
  for (const auto& x : mesh.points) {
    EXPECT_TRUE((x.array() >= box.min.array() - tolerance).all() && (x.array() <= box.max.array() + tolerance).all())
        << x.transpose();
  }
}

SurfaceMesh square(double half, double z) {
  return {{Vec3(-half, -half, z), Vec3(half, -half, z), Vec3(half, half, z), Vec3(-half, half, z)}, {{0, 1, 2, 3}}};
}

}  // namespace

TEST(ClipToBox, PolygonInsideIsKeptWithItsPoints) {
  SurfaceMesh mesh = square(0.25, 0.5);
  for (auto& x : mesh.points) x += Vec3(0.5, 0.5, 0);
  const SurfaceMesh clipped = clipMeshToBox(mesh, kUnitCube);
  ASSERT_EQ(clipped.polygons.size(), 1u);
  EXPECT_EQ(clipped.points, mesh.points);
  EXPECT_NEAR(area(clipped), 0.25, 1e-15);
}

TEST(ClipToBox, PolygonOutsideDrawsNothing) {
  SurfaceMesh gate = square(0.25, 0.5);
  for (auto& x : gate.points) x += Vec3(0.5, 0.5, 1.5);  // a gate 1.5 m above the domain's top
  const SurfaceMesh clipped = clipMeshToBox(gate, kUnitCube);
  EXPECT_TRUE(clipped.polygons.empty());
  EXPECT_TRUE(clipped.points.empty());
}

TEST(ClipToBox, PolygonAcrossACornerKeepsTheQuarterInside) {
  // The square [-1, 1]^2 at z = 0.5 around the box's edge x = y = 0: a quarter of it, the unit square, is inside.
  const SurfaceMesh clipped = clipMeshToBox(square(1, 0.5), kUnitCube);
  ASSERT_EQ(clipped.polygons.size(), 1u);
  EXPECT_NEAR(area(clipped), 1, 1e-14);
  expectWithin(clipped, kUnitCube, 0);
}

TEST(ClipToBox, TriangleCutByTwoFaces) {
  // The triangle x >= 0.5, y <= 0.5, y >= x - 1 at z = 0.2, cut by the faces x = 1 and y = 0: for x in
  // [0.5, 1] the hypotenuse y = x - 1 is below y = 0, so what is inside is the rectangle [0.5, 1] x [0, 0.5].
  const std::vector<Vec3> triangle = {Vec3(0.5, -0.5, 0.2), Vec3(1.5, 0.5, 0.2), Vec3(0.5, 0.5, 0.2)};
  const auto clipped = clipPolygonToBox(triangle, kUnitCube, 0);
  EXPECT_EQ(clipped.size(), 4u);
  EXPECT_NEAR(area(clipped), 0.25, 1e-15);
}

TEST(ClipToBox, ObliqueEdgeIsCutWhereItCrossesTheFace) {
  // The triangle (0, 0), (2, 1), (0, 1) at z = 0.5, cut by x = 1: its edge y = x / 2 crosses the face at
  // (1, 0.5), which leaves (0, 0), (1, 0.5), (1, 1), (0, 1): the unit square less the triangle under y = x / 2,
  // area 1 - 1/4.
  const std::vector<Vec3> triangle = {Vec3(0, 0, 0.5), Vec3(2, 1, 0.5), Vec3(0, 1, 0.5)};
  const auto clipped = clipPolygonToBox(triangle, kUnitCube, 0);
  ASSERT_EQ(clipped.size(), 4u);
  EXPECT_NEAR((clipped[1] - Vec3(1, 0.5, 0.5)).norm(), 0, 1e-15);
  EXPECT_NEAR(area(clipped), 0.75, 1e-15);
}

TEST(ClipToBox, InclinedPlaneThroughTheCubeIsTheRegularHexagon) {
  // The plane through the centre with normal (1, 1, 1) cuts the unit cube in a regular hexagon of side
  // sqrt(2)/2: area 3 sqrt(3)/2 * side^2 = 3 sqrt(3)/4.
  const PlaneWall wall(0, Vec3(0.5, 0.5, 0.5), Vec3(1, 1, 1));
  const SurfaceMesh clipped = clipMeshToBox(wall.surface(kUnitCube), kUnitCube);
  ASSERT_EQ(clipped.polygons.size(), 1u);
  EXPECT_EQ(clipped.polygons[0].size(), 6u);
  EXPECT_NEAR(area(clipped), 3 * std::sqrt(3.0) / 4, 1e-12);
  expectWithin(clipped, kUnitCube, 1e-12);
}

TEST(ClipToBox, PlaneOnAFaceOfTheDomainIsThatFace) {
  // A floor on the domain's bottom: on the boundary, not outside it (the tolerance), area 2 x 3.
  const Box domain{Vec3(0, 0, 0), Vec3(2, 3, 1)};
  const PlaneWall floor(0, Vec3(0, 0, 0), Vec3(0, 0, 1));
  const SurfaceMesh clipped = clipMeshToBox(floor.surface(domain), domain);
  ASSERT_EQ(clipped.polygons.size(), 1u);
  EXPECT_NEAR(area(clipped), 6, 1e-12);
}

TEST(ClipToBox, FloorJustBelowTheBottomFaceByRoundOffIsKept) {
  // A floor polygon wider than the domain whose motion left it 1e-15 m below the bottom face: within the
  // tolerance it is on the face, so its part inside, the unit square, is drawn.
  const SurfaceMesh clipped = clipMeshToBox(square(2, -1e-15), kUnitCube);
  ASSERT_EQ(clipped.polygons.size(), 1u);
  EXPECT_NEAR(area(clipped), 1, 1e-14);
  // Beyond the tolerance (1e-9 of the diagonal) it is outside.
  EXPECT_TRUE(clipMeshToBox(square(2, -1e-6), kUnitCube).polygons.empty());
}

TEST(ClipToBox, PlaneThatMissesTheDomainDrawsNothing) {
  // PlaneWall::surface draws a square of the view's size at a plane that misses the view; clipped, it goes.
  const PlaneWall away(0, Vec3(0, 0, 2.5), Vec3(0, 0, 1));
  ASSERT_FALSE(away.surface(kUnitCube).polygons.empty());
  EXPECT_TRUE(clipMeshToBox(away.surface(kUnitCube), kUnitCube).polygons.empty());
}

TEST(ClipToBox, PolygonTouchingTheBoxAtAnEdgeOnlyDrawsNothing) {
  // The vertical square x = 1 + t, t in [0, 1], y in [0, 1], at z in [1, 2]: it meets the cube along the edge
  // x = 1, z = 1 only, with no area inside.
  const std::vector<Vec3> outside = {Vec3(1, 0, 1), Vec3(2, 0, 2), Vec3(2, 1, 2), Vec3(1, 1, 1)};
  EXPECT_TRUE(clipPolygonToBox(outside, kUnitCube, 1e-12).empty());
}
