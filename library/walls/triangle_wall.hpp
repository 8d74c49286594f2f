#pragma once
// A wall made of triangles: a thin shell that particles touch from either side. Contacts are with the
// closest point of each triangle (face, edge or vertex); a closest point shared by neighbouring triangles
// counts once, and an edge or vertex point lying on a nearer triangle not at all. Used by 'mesh' (STL files) and 'polygon' (a fan of triangles).
#include <algorithm>
#include <array>
#include <cmath>
#include <unordered_map>
#include <vector>

#include "walls/wall.hpp"

namespace dpm {

using Triangle = std::array<Vec3, 3>;

// Closest point of triangle t to p (Ericson, Real-Time Collision Detection, 5.1.5).
Vec3 closestPointOnTriangle(const Vec3& p, const Triangle& t);

class TriangleWall final : public Wall {
 public:
  TriangleWall(int species, std::vector<Triangle> triangles, const Vec3& reference, WallMotion motion)
      : Wall(species, reference, std::move(motion)), triangles_(std::move(triangles)) {
    for (auto& t : triangles_)
      for (auto& v : t) v -= reference;  // body frame
    // Grid cells about twice the mean triangle size: each query visits a few cells with a few triangles.
    double size = 0;
    for (const auto& t : triangles_) size += (t[1] - t[0]).norm() + (t[2] - t[0]).norm();
    cell_ = std::max(2 * size / (2.0 * static_cast<double>(triangles_.size())), 1e-12);
    for (std::uint32_t k = 0; k < triangles_.size(); ++k) {
      const auto& t = triangles_[k];
      const Vec3 lo = t[0].cwiseMin(t[1]).cwiseMin(t[2]), hi = t[0].cwiseMax(t[1]).cwiseMax(t[2]);
      forCells(lo, hi, [&](long long key) { grid_[key].push_back(k); });
    }
    stamp_.assign(triangles_.size(), 0);
  }

  std::size_t triangleCount() const { return triangles_.size(); }

  SurfaceMesh surface(const Box&) const override {
    SurfaceMesh mesh;
    for (const auto& t : triangles_) {
      const int base = static_cast<int>(mesh.points.size());
      for (const auto& v : t) mesh.points.push_back(toWorld(v));
      mesh.polygons.push_back({base, base + 1, base + 2});
    }
    return mesh;
  }

 protected:
  void localContacts(const Vec3& x, double range, std::vector<WallContact>& out) const override {
    ++query_;
    candidates_.clear();
    forCells(x - Vec3::Constant(range), x + Vec3::Constant(range), [&](long long key) {
      const auto it = grid_.find(key);
      if (it == grid_.end()) return;
      for (std::uint32_t k : it->second) {
        if (stamp_[k] == query_) continue;  // already seen through another cell
        stamp_[k] = query_;
        const Vec3 q = closestPointOnTriangle(x, triangles_[k]);
        const double d = (x - q).norm();
        if (d >= range || d == 0) continue;
        bool shared = false;  // the same edge or vertex point, reached through a neighbouring triangle
        for (std::size_t c = 0; c < candidates_.size() && !shared; ++c)
          shared = (candidates_[c].point - q).squaredNorm() <= 1e-24 + 1e-18 * d * d;
        if (!shared) candidates_.push_back({q, d, k});
      }
    });
    // An edge or vertex point that also lies on a triangle whose own closest point is nearer is not a second
    // contact: the surface there is that triangle (a sphere over one triangle of a flat plate, near an
    // internal edge, touches the plate once). Face contacts of different triangles (concave corners) stay.
    for (const Candidate& c : candidates_) {
      bool covered = false;
      for (const Candidate& other : candidates_) {
        if (covered) break;
        if (&other == &c || other.distance >= c.distance * (1 - 1e-12)) continue;
        covered = (closestPointOnTriangle(c.point, triangles_[other.triangle]) - c.point).squaredNorm() <=
                  1e-24 + 1e-18 * c.distance * c.distance;
      }
      if (!covered) out.push_back({c.distance, (x - c.point) / c.distance, c.triangle});
    }
  }

 private:
  template <class Visit>
  void forCells(const Vec3& lo, const Vec3& hi, Visit&& visit) const {
    const auto index = [&](double v) { return static_cast<long long>(std::floor(v / cell_)); };
    for (long long i = index(lo.x()); i <= index(hi.x()); ++i)
      for (long long j = index(lo.y()); j <= index(hi.y()); ++j)
        for (long long k = index(lo.z()); k <= index(hi.z()); ++k)
          visit((i * 73856093LL) ^ (j * 19349663LL) ^ (k * 83492791LL));
  }

  std::vector<Triangle> triangles_;
  double cell_ = 1;
  std::unordered_map<long long, std::vector<std::uint32_t>> grid_;
  // Scratch space of the queries (the engine queries walls from one thread).
  mutable std::vector<std::uint32_t> stamp_;
  mutable std::uint32_t query_ = 0;
  struct Candidate {
    Vec3 point;
    double distance;
    std::uint32_t triangle;
  };
  mutable std::vector<Candidate> candidates_;
};

}  // namespace dpm
