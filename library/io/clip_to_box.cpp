#include "io/clip_to_box.hpp"

#include <array>

namespace dpm {
namespace {

// One face of the box as a half-space: the signed distance of x inside it (positive inside).
struct Face {
  int axis;
  double bound;
  double sign;  // +1: x[axis] >= bound is inside (a min face); -1: x[axis] <= bound (a max face)
  double inside(const Vec3& x) const { return sign * (x[axis] - bound); }
};

std::vector<Vec3> clipAgainst(const std::vector<Vec3>& polygon, const Face& face, double tolerance) {
  std::vector<Vec3> out;
  const std::size_t n = polygon.size();
  for (std::size_t k = 0; k < n; ++k) {
    const Vec3& a = polygon[k];
    const Vec3& b = polygon[(k + 1) % n];
    // Within the tolerance a corner is on the face: it is kept, and an edge from it is never cut there.
    double da = face.inside(a), db = face.inside(b);
    if (da >= -tolerance && da < 0) da = 0;
    if (db >= -tolerance && db < 0) db = 0;
    const bool aIn = da >= 0, bIn = db >= 0;
    if (aIn) out.push_back(a);
    if (aIn != bIn && da != 0 && db != 0) {
      Vec3 cut = a + (b - a) * (da / (da - db));
      cut[face.axis] = face.bound;  // exactly on the face, whatever the division rounded to
      out.push_back(cut);
    }
  }
  return out;
}

std::vector<Vec3> withoutRepeats(const std::vector<Vec3>& polygon, double tolerance) {
  std::vector<Vec3> out;
  for (const Vec3& x : polygon)
    if (out.empty() || (x - out.back()).norm() > tolerance) out.push_back(x);
  while (out.size() > 1 && (out.front() - out.back()).norm() <= tolerance) out.pop_back();
  return out;
}

bool inside(const Vec3& x, const Box& box, double tolerance) {
  return (x.array() >= box.min.array() - tolerance).all() && (x.array() <= box.max.array() + tolerance).all();
}

}  // namespace

std::vector<Vec3> clipPolygonToBox(const std::vector<Vec3>& polygon, const Box& box, double tolerance) {
  const std::array<Face, 6> faces = {Face{0, box.min.x(), 1},  Face{0, box.max.x(), -1}, Face{1, box.min.y(), 1},
                                     Face{1, box.max.y(), -1}, Face{2, box.min.z(), 1},  Face{2, box.max.z(), -1}};
  std::vector<Vec3> clipped = polygon;
  for (const Face& face : faces) {
    if (clipped.empty()) break;
    clipped = clipAgainst(clipped, face, tolerance);
  }
  clipped = withoutRepeats(clipped, tolerance);
  if (clipped.size() < 3) clipped.clear();
  return clipped;
}

SurfaceMesh clipMeshToBox(const SurfaceMesh& mesh, const Box& box) {
  const double tolerance = kClipRelativeTolerance * box.size().norm();
  SurfaceMesh out;
  std::vector<int> kept(mesh.points.size(), -1);  // index in `out` of a shared point, once used
  for (const auto& polygon : mesh.polygons) {
    bool whole = true;
    for (int k : polygon) whole = whole && inside(mesh.points[static_cast<std::size_t>(k)], box, tolerance);
    std::vector<int> drawn;
    if (whole) {
      for (int k : polygon) {
        int& index = kept[static_cast<std::size_t>(k)];
        if (index < 0) {
          index = static_cast<int>(out.points.size());
          out.points.push_back(mesh.points[static_cast<std::size_t>(k)]);
        }
        drawn.push_back(index);
      }
    } else {
      std::vector<Vec3> corners;
      for (int k : polygon) corners.push_back(mesh.points[static_cast<std::size_t>(k)]);
      for (const Vec3& x : clipPolygonToBox(corners, box, tolerance)) {
        drawn.push_back(static_cast<int>(out.points.size()));
        out.points.push_back(x);
      }
    }
    if (drawn.size() >= 3) out.polygons.push_back(std::move(drawn));
  }
  return out;
}

}  // namespace dpm
