// Wall 'intersection': a convex solid, the intersection of half-spaces (boxes, wedges, prisms, the blocks
// hoppers and funnels are built from); particles are outside it. The closest point is exact: it lies on a
// face, an edge (two planes) or a corner (three planes), and the nearest feasible one of those is taken.
#include <Eigen/Dense>

#include <bit>
#include <limits>

#include "core/diagnostics.hpp"
#include "engine/build_context.hpp"
#include "registry/factory.hpp"
#include "walls/wall.hpp"

namespace dpm {
namespace {

struct HalfSpace {
  Vec3 normal;    // outward, unit
  double offset;  // normal . x <= offset inside
};

class IntersectionWall final : public Wall {
 public:
  IntersectionWall(int species, std::vector<HalfSpace> planes, const Vec3& reference, double scale, WallMotion motion)
      : Wall(species, reference, std::move(motion)), planes_(std::move(planes)), tolerance_(1e-12 * scale) {
    for (auto& h : planes_) h.offset -= h.normal.dot(reference);  // body frame
  }

  // A prism along the direction: every face parallel to it.
  bool invariantAlong(const Vec3& direction) const override {
    for (const auto& h : planes_)
      if (std::abs(directionToWorld(h.normal).dot(direction)) > 1e-9) return false;
    return true;
  }
  // Unbounded if some direction v leaves every half-space (normal . v <= 0). Such a cone of directions, when
  // not zero, has an edge where two faces' planes meet, along the cross product of their normals.
  bool unbounded() const override {
    bool anyEdge = false;
    for (std::size_t a = 0; a < planes_.size(); ++a)
      for (std::size_t b = a + 1; b < planes_.size(); ++b) {
        const Vec3 edge = planes_[a].normal.cross(planes_[b].normal);
        if (edge.norm() < 1e-12) continue;
        anyEdge = true;
        for (const double sign : {1.0, -1.0}) {
          bool leavesAll = true;
          for (const auto& h : planes_) leavesAll = leavesAll && sign * h.normal.dot(edge) <= 1e-12 * edge.norm();
          if (leavesAll) return true;
        }
      }
    return !anyEdge;  // all faces parallel: a slab or a half-space
  }

  // The convex solid itself (particles are outside it). Bounded: the box of its corners and its volume, the sum
  // over its faces of area x height / 3 seen from a point inside (the corners' mean); an unbounded one: the
  // whole of space as bounds, its volume left to Monte Carlo.
  std::optional<WallSolid> solid() const override {
    std::vector<HalfSpace> world;
    for (const auto& h : planes_) {
      const Vec3 n = directionToWorld(h.normal);
      world.push_back({n, h.offset + n.dot(reference())});
    }
    WallSolid s;
    s.signedDistance = [world](const Vec3& x) {
      double d = -std::numeric_limits<double>::infinity();
      for (const auto& h : world) d = std::max(d, h.normal.dot(x) - h.offset);
      return d;
    };
    const double inf = std::numeric_limits<double>::infinity();
    s.bounds = {Vec3::Constant(-inf), Vec3::Constant(inf)};
    if (unbounded()) return s;
    const SurfaceMesh mesh = surface(Box{});
    if (mesh.points.empty()) return s;
    Box box{Vec3::Constant(inf), Vec3::Constant(-inf)};
    Vec3 centre = Vec3::Zero();
    for (const auto& q : mesh.points) box.min = box.min.cwiseMin(q), box.max = box.max.cwiseMax(q), centre += q;
    centre /= static_cast<double>(mesh.points.size());
    double volume = 0;
    for (const auto& polygon : mesh.polygons) {
      Vec3 area = Vec3::Zero();  // twice the vector area, by the fan from the first corner
      const Vec3& first = mesh.points[static_cast<std::size_t>(polygon[0])];
      for (std::size_t k = 1; k + 1 < polygon.size(); ++k)
        area += (mesh.points[static_cast<std::size_t>(polygon[k])] - first)
                    .cross(mesh.points[static_cast<std::size_t>(polygon[k + 1])] - first);
      volume += std::abs(area.dot(first - centre)) / 6;  // the pyramid on the face with its apex at the centre
    }
    s.bounds = box;
    s.volumeWithin = [box, volume](const Box& within) -> std::optional<double> {
      if (!within.contains(box)) return std::nullopt;
      return volume;
    };
    return s;
  }

  SurfaceMesh surface(const Box&) const override {  // a bounded solid: drawn whole
    // Each face: the corners (three-plane points) that lie on it and inside all others, ordered by angle.
    SurfaceMesh mesh;
    const std::size_t n = planes_.size();
    std::vector<Vec3> corners;
    for (std::size_t a = 0; a < n; ++a)
      for (std::size_t b = a + 1; b < n; ++b)
        for (std::size_t c = b + 1; c < n; ++c) {
          Eigen::Matrix3d m;
          m << planes_[a].normal.transpose(), planes_[b].normal.transpose(), planes_[c].normal.transpose();
          if (std::abs(m.determinant()) < 1e-12) continue;
          const Vec3 q = m.inverse() * Vec3(planes_[a].offset, planes_[b].offset, planes_[c].offset);
          if (inside(q)) corners.push_back(q);
        }
    for (std::size_t f = 0; f < n; ++f) {
      std::vector<Vec3> face;
      for (const auto& q : corners)
        if (std::abs(planes_[f].normal.dot(q) - planes_[f].offset) <= 1e3 * tolerance_ + 1e-12) face.push_back(q);
      if (face.size() < 3) continue;  // an unbounded face: not drawn
      Vec3 centre = Vec3::Zero();
      for (const auto& q : face) centre += q;
      centre /= static_cast<double>(face.size());
      const Vec3 u = planes_[f].normal.unitOrthogonal(), w = planes_[f].normal.cross(u);
      std::sort(face.begin(), face.end(), [&](const Vec3& p, const Vec3& q) {
        return std::atan2((p - centre).dot(w), (p - centre).dot(u)) < std::atan2((q - centre).dot(w), (q - centre).dot(u));
      });
      std::vector<int> polygon;
      for (const auto& q : face) {
        polygon.push_back(static_cast<int>(mesh.points.size()));
        mesh.points.push_back(toWorld(q));
      }
      mesh.polygons.push_back(polygon);
    }
    return mesh;
  }

 protected:
  void localContacts(const Vec3& x, double range, std::vector<WallContact>& out) const override {
    double outside = -std::numeric_limits<double>::infinity();
    std::size_t deepest = 0;
    for (std::size_t k = 0; k < planes_.size(); ++k) {
      const double s = planes_[k].normal.dot(x) - planes_[k].offset;
      if (s > outside) outside = s, deepest = k;
    }
    if (outside >= range) return;  // the distance is at least the largest plane distance
    if (outside <= 0) {            // centre inside the solid: push out through the nearest face
      out.push_back({outside, planes_[deepest].normal, static_cast<std::uint32_t>(1u << deepest)});
      return;
    }
    double best = std::numeric_limits<double>::infinity();
    Vec3 bestPoint = Vec3::Zero();
    std::uint32_t bestSet = 0;
    const std::size_t n = planes_.size();
    auto consider = [&](const Vec3& q, std::uint32_t set) {
      if (!inside(q)) return;
      const double d = (x - q).norm();
      if (d < best) best = d, bestPoint = q, bestSet = set;
    };
    for (std::size_t a = 0; a < n; ++a) {
      const HalfSpace& A = planes_[a];
      consider(x - (A.normal.dot(x) - A.offset) * A.normal, 1u << a);
      for (std::size_t b = a + 1; b < n; ++b) {
        const HalfSpace& B = planes_[b];
        Eigen::Matrix2d m;
        m << 1, A.normal.dot(B.normal), A.normal.dot(B.normal), 1;
        if (std::abs(m.determinant()) < 1e-12) continue;
        const Eigen::Vector2d ab = m.inverse() * Eigen::Vector2d(A.normal.dot(x) - A.offset, B.normal.dot(x) - B.offset);
        consider(x - ab[0] * A.normal - ab[1] * B.normal, (1u << a) | (1u << b));
        for (std::size_t c = b + 1; c < n; ++c) {
          Eigen::Matrix3d m3;
          m3 << A.normal.transpose(), B.normal.transpose(), planes_[c].normal.transpose();
          if (std::abs(m3.determinant()) < 1e-12) continue;
          consider(m3.inverse() * Vec3(A.offset, B.offset, planes_[c].offset), (1u << a) | (1u << b) | (1u << c));
        }
      }
    }
    if (best < range && best > 0) out.push_back({best, (x - bestPoint) / best, bestSet});
  }

 private:
  bool inside(const Vec3& q) const {
    for (const auto& h : planes_)
      if (h.normal.dot(q) - h.offset > tolerance_) return false;
    return true;
  }
  std::vector<HalfSpace> planes_;
  double tolerance_;
};

}  // namespace

void registerIntersectionWall(Catalog& catalog) {
  Spec plane("half_space", "one face of the solid: the solid is on the side opposite to the normal");
  plane.vector("point", Dimension::Length(), "a point on the face");
  plane.vector("normal", Dimension::none(), "outward normal of the face (normalised on load)");
  Spec s("intersection", "a convex solid, the intersection of half-spaces (up to 20), that particles stay outside of");
  s.sectionList("faces", std::move(plane), "the half-spaces");
  s.reference("species", "species", "the material of the wall");
  s.vector("rotation_centre", Dimension::Length(), "reference point of the motion (default: the first face's point)")
      .optional();
  declareMotion(s);
  Factory<Wall>::add(catalog, "wall", std::move(s), [](const Params& p, BuildContext& context) {
    const auto& faces = p.list("faces");
    if (faces.empty() || faces.size() > 20)
      throw CaseError(p.whereOf("faces"), "an intersection needs between 1 and 20 faces, got " + std::to_string(faces.size()));
    std::vector<HalfSpace> planes;
    double scale = 0;
    for (const auto& f : faces) {
      if (f.vector("normal").norm() == 0) throw CaseError(f.whereOf("normal"), "'normal' must not be zero");
      const Vec3 n = f.vector("normal").normalized();
      planes.push_back({n, n.dot(f.vector("point"))});
      scale = std::max(scale, f.vector("point").norm());
    }
    const Vec3 reference = p.has("rotation_centre") ? p.vector("rotation_centre") : faces[0].vector("point");
    return std::make_unique<IntersectionWall>(context.speciesIndex(p, "species"), std::move(planes), reference,
                                              std::max(scale, 1e-3), WallMotion::fromParams(p));
  });
}

}  // namespace dpm
