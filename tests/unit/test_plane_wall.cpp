#include <gtest/gtest.h>

#include "walls/plane_wall.hpp"

using namespace dpm;

TEST(PlaneWall, DistanceAndNormal) {
  const PlaneWall wall(0, Vec3(0, 0, 1), Vec3(0, 0, 2), TimeVector());  // normal is normalised
  double d;
  Vec3 n;
  EXPECT_TRUE(wall.distance(Vec3(5, -3, 1.25), 0.5, d, n));
  EXPECT_DOUBLE_EQ(d, 0.25);
  EXPECT_EQ(n, Vec3(0, 0, 1));
  EXPECT_FALSE(wall.distance(Vec3(0, 0, 2), 0.5, d, n));  // out of range: no contact possible
}

TEST(PlaneWall, InclinedPlane) {
  const Vec3 normal = Vec3(1, 1, 0).normalized();
  const PlaneWall wall(0, Vec3(1, 0, 0), Vec3(1, 1, 0), TimeVector());
  double d;
  Vec3 n;
  wall.distance(Vec3(2, 1, 7), 10, d, n);
  EXPECT_NEAR(d, std::sqrt(2.0), 1e-15);
  EXPECT_NEAR((n - normal).norm(), 0, 1e-15);
}

TEST(PlaneWall, MovesWithItsVelocityExpression) {
  std::string error;
  PlaneWall wall(0, Vec3::Zero(), Vec3(0, 0, 1), TimeVector({TimeFunction(0.0), TimeFunction(0.0),
                                                             *TimeFunction::parse("2*t", &error)}));
  // z(t) = t^2; the midpoint rule integrates a linear velocity exactly.
  for (int k = 0; k < 10; ++k) wall.advance(0.1 * k, 0.1);
  EXPECT_NEAR(wall.point().z(), 1.0, 1e-12);
  EXPECT_NEAR(wall.velocityAt(Vec3::Zero()).z(), 2.0, 1e-12);
}

TEST(PlaneWall, SurfaceIsTheCutThroughTheViewBox) {
  const PlaneWall wall(0, Vec3(0, 0, 0.5), Vec3(0, 0, 1), TimeVector());
  const SurfaceMesh mesh = wall.surface(Box{Vec3(0, 0, 0), Vec3(1, 2, 1)});
  ASSERT_EQ(mesh.points.size(), 4u);
  for (const auto& p : mesh.points) EXPECT_DOUBLE_EQ(p.z(), 0.5);
  ASSERT_EQ(mesh.polygons.size(), 1u);
  EXPECT_EQ(mesh.polygons[0].size(), 4u);
}

TEST(PlaneWall, WallOnAFaceOfTheViewIsThatFace) {
  const PlaneWall wall(0, Vec3(0, 0, 0), Vec3(1, 0, 0), TimeVector());
  const SurfaceMesh mesh = wall.surface(Box{Vec3(0, 0, 0), Vec3(1, 2, 3)});
  ASSERT_EQ(mesh.points.size(), 4u);
  for (const auto& p : mesh.points) {
    EXPECT_DOUBLE_EQ(p.x(), 0);
    EXPECT_TRUE(p.y() == 0 || p.y() == 2);
    EXPECT_TRUE(p.z() == 0 || p.z() == 3);
  }
}
