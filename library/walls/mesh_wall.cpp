// Wall 'mesh': a triangle mesh read from an STL file (through VTK's reader), a thin shell that particles
// touch from either side. Contacts are with the closest point of each triangle (face, edge or vertex);
// a closest point shared by neighbouring triangles counts once.
#include <vtkCellArray.h>
#include <vtkPolyData.h>
#include <vtkSTLReader.h>
#include <vtkSmartPointer.h>

#include <array>
#include <cmath>
#include <filesystem>
#include <unordered_map>

#include "core/diagnostics.hpp"
#include "engine/build_context.hpp"
#include "registry/factory.hpp"
#include "walls/wall.hpp"

namespace dpm {
namespace {

using Triangle = std::array<Vec3, 3>;

// Closest point of triangle abc to p (Ericson, Real-Time Collision Detection, 5.1.5).
Vec3 closestPointOnTriangle(const Vec3& p, const Triangle& t) {
  const Vec3 &a = t[0], &b = t[1], &c = t[2];
  const Vec3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return a;
  const Vec3 bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return a + (d1 / (d1 - d3)) * ab;
  const Vec3 cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return a + (d2 / (d2 - d6)) * ac;
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) return b + ((d4 - d3) / ((d4 - d3) + (d5 - d6))) * (c - b);
  const double denom = 1 / (va + vb + vc);
  return a + ab * (vb * denom) + ac * (vc * denom);
}

class MeshWall final : public Wall {
 public:
  MeshWall(int species, std::vector<Triangle> triangles, const Vec3& reference, WallMotion motion)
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
    const std::size_t first = out.size();
    closest_.clear();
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
        for (std::size_t c = 0; c < closest_.size() && !shared; ++c)
          shared = (closest_[c] - q).squaredNorm() <= 1e-24 + 1e-18 * d * d;
        if (shared) continue;
        closest_.push_back(q);
        out.push_back({d, (x - q) / d, k});
      }
    });
    (void)first;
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
  mutable std::vector<Vec3> closest_;
};

std::vector<Triangle> readStl(const std::filesystem::path& file, double scale, const SourceLocation& where) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec))
    throw CaseError(where, "cannot open the mesh file '" + file.string() + "'");
  auto reader = vtkSmartPointer<vtkSTLReader>::New();
  reader->SetFileName(file.c_str());
  reader->Update();
  vtkPolyData* data = reader->GetOutput();
  std::vector<Triangle> triangles;
  vtkCellArray* polys = data ? data->GetPolys() : nullptr;
  if (polys) {
    polys->InitTraversal();
    vtkIdType n;
    const vtkIdType* ids;
    while (polys->GetNextCell(n, ids)) {
      if (n != 3) continue;
      Triangle t;
      for (int v = 0; v < 3; ++v) {
        double p[3];
        data->GetPoint(ids[v], p);
        t[v] = scale * Vec3(p[0], p[1], p[2]);
      }
      if ((t[1] - t[0]).cross(t[2] - t[0]).norm() > 0) triangles.push_back(t);  // drop degenerate triangles
    }
  }
  if (triangles.empty()) throw CaseError(where, "the mesh file '" + file.string() + "' holds no triangles (not an STL file?)");
  return triangles;
}

}  // namespace

void registerMeshWall(Catalog& catalog) {
  Spec s("mesh", "a triangle mesh from an STL file (ASCII or binary): a thin shell touched from either side");
  s.string("file", "STL file, relative to the case file's folder");
  s.real("scale", Dimension::none(), "factor applied to the file's coordinates (0.001 for a file in mm)")
      .byDefault("1")
      .in(Range::positive());
  s.vector("rotation_centre", Dimension::Length(), "reference point of the motion (after scaling)").byDefault("0 0 0");
  s.reference("species", "species", "the material of the wall");
  declareMotion(s);
  Factory<Wall>::add(catalog, "wall", std::move(s), [](const Params& p, BuildContext& context) {
    const std::filesystem::path file = context.caseFolder / p.string("file");
    return std::make_unique<MeshWall>(context.speciesIndex(p, "species"), readStl(file, p.real("scale"), p.whereOf("file")),
                                      p.vector("rotation_centre"), WallMotion::fromParams(p));
  });
}

}  // namespace dpm
