// Wall 'mesh': a triangle mesh read from an STL file (through VTK's reader).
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
#include "walls/triangle_wall.hpp"

namespace dpm {
namespace {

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
    return std::make_unique<TriangleWall>(context.speciesIndex(p, "species"), readStl(file, p.real("scale"), p.whereOf("file")),
                                      p.vector("rotation_centre"), WallMotion::fromParams(p));
  });
}

}  // namespace dpm
