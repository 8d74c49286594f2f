#include "io/vtk_datasets.hpp"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkIntArray.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkTypeInt64Array.h>

#include "engine/simulation.hpp"
#include "io/clip_to_box.hpp"
#include "io/particle_index.hpp"

namespace dpm {
namespace {

vtkSmartPointer<vtkDoubleArray> vectorArray(const char* name, const std::vector<Vec3>& values, std::size_t n) {
  auto a = vtkSmartPointer<vtkDoubleArray>::New();
  a->SetName(name);
  a->SetNumberOfComponents(3);
  a->SetNumberOfTuples(static_cast<vtkIdType>(n));
  for (std::size_t i = 0; i < n; ++i) a->SetTuple(static_cast<vtkIdType>(i), values[i].data());
  return a;
}

vtkSmartPointer<vtkDoubleArray> emptyVectorArray(const char* name) {
  auto a = vtkSmartPointer<vtkDoubleArray>::New();
  a->SetName(name);
  a->SetNumberOfComponents(3);
  return a;
}

// Where the line of a particle pair ends. The partner's centre comes from the store, unless the partner
// touches across a periodic face: the store then holds the original on the other side of the domain, and
// the line goes to its image, first centre + normal * (centre distance). That is where the image is for
// any two radii, not only equal ones (mirroring the first centre in the contact point would be off when
// the radii differ).
Vec3 partnerCentre(const ParticleStore& p, const ParticleIndex& index, std::size_t first, const ContactRecord& c) {
  const Vec3& x = p.position[first];
  const auto second = index.find(c.second);
  if (!second) return 2 * c.point - x;  // not on this rank: the mirror image is the best guess there is
  const double distance = p.radius[first] + p.radius[*second] - c.overlap;
  const Vec3 image = x + distance * c.normal;
  // An original closer to the image than the two radii is the partner itself; periodic shifts are whole
  // domain lengths, far larger.
  const bool direct = (p.position[*second] - image).norm() < 0.5 * (p.radius[first] + p.radius[*second]);
  return direct ? p.position[*second] : image;
}

}  // namespace

std::vector<int> coordinationNumbers(const ParticleStore& p, const std::vector<ContactRecord>& contacts) {
  const ParticleIndex index(p);
  std::vector<int> count(p.owned(), 0);
  auto add = [&](std::uint64_t id) {
    if (const auto i = index.find(id)) ++count[*i];
  };
  for (const auto& c : contacts) {
    if (c.overlap <= 0) continue;  // within an adhesion range, not touching
    add(c.first);
    if (c.wall < 0) add(c.second);
  }
  return count;
}

vtkSmartPointer<vtkUnstructuredGrid> particleGrid(const ParticleStore& p, const std::vector<int>& coordination) {
  const std::size_t n = p.owned();
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(static_cast<vtkIdType>(n));
  auto cells = vtkSmartPointer<vtkCellArray>::New();
  auto radius = vtkSmartPointer<vtkDoubleArray>::New();
  radius->SetName("radius");
  radius->SetNumberOfTuples(static_cast<vtkIdType>(n));
  auto species = vtkSmartPointer<vtkIntArray>::New();
  species->SetName("species");
  species->SetNumberOfTuples(static_cast<vtkIdType>(n));
  auto id = vtkSmartPointer<vtkTypeInt64Array>::New();
  id->SetName("id");
  id->SetNumberOfTuples(static_cast<vtkIdType>(n));
  auto contacts = vtkSmartPointer<vtkIntArray>::New();
  contacts->SetName("coordination");
  contacts->SetNumberOfTuples(static_cast<vtkIdType>(n));
  for (std::size_t i = 0; i < n; ++i) {
    const auto k = static_cast<vtkIdType>(i);
    points->SetPoint(k, p.position[i].data());
    cells->InsertNextCell(1, &k);
    radius->SetValue(k, p.radius[i]);
    species->SetValue(k, p.species[i]);
    id->SetValue(k, static_cast<vtkTypeInt64>(p.id[i]));
    contacts->SetValue(k, coordination[i]);
  }
  auto grid = vtkSmartPointer<vtkUnstructuredGrid>::New();
  grid->SetPoints(points);
  grid->SetCells(VTK_VERTEX, cells);
  auto* data = grid->GetPointData();
  data->AddArray(radius);
  data->AddArray(vectorArray("velocity", p.velocity, n));
  data->AddArray(vectorArray("angular_velocity", p.angularVelocity, n));
  data->AddArray(species);
  data->AddArray(id);
  data->AddArray(vectorArray("force", p.force, n));
  data->AddArray(vectorArray("torque", p.torque, n));
  data->AddArray(contacts);
  return grid;
}

vtkSmartPointer<vtkPolyData> wallSurfaces(const Simulation& s) {
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->SetDataTypeToDouble();
  auto polygons = vtkSmartPointer<vtkCellArray>::New();
  auto wallIndex = vtkSmartPointer<vtkIntArray>::New();
  wallIndex->SetName("wall");
  auto force = emptyVectorArray("force");
  for (std::size_t w = 0; w < s.walls().size(); ++w) {
    // Only what is inside the domain: a wall that left it draws no polygon, and the file stays in the series
    // (with no cells), so that ParaView's time series has a walls file for every snapshot.
    const Box& domain = s.settings().domain;
    const SurfaceMesh mesh = clipMeshToBox(s.walls()[w]->surface(domain), domain);
    const vtkIdType base = points->GetNumberOfPoints();
    for (const auto& x : mesh.points) points->InsertNextPoint(x.data());
    for (const auto& polygon : mesh.polygons) {
      std::vector<vtkIdType> ids;
      for (int k : polygon) ids.push_back(base + k);
      polygons->InsertNextCell(static_cast<vtkIdType>(ids.size()), ids.data());
      wallIndex->InsertNextValue(static_cast<int>(w));
      force->InsertNextTuple(s.walls()[w]->force.data());
    }
  }
  auto data = vtkSmartPointer<vtkPolyData>::New();
  data->SetPoints(points);
  data->SetPolys(polygons);
  data->GetCellData()->AddArray(wallIndex);
  data->GetCellData()->AddArray(force);
  return data;
}

vtkSmartPointer<vtkPolyData> contactNetwork(const ParticleStore& p, const std::vector<ContactRecord>& contacts) {
  const ParticleIndex index(p);
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->SetDataTypeToDouble();
  auto lines = vtkSmartPointer<vtkCellArray>::New();
  auto normalForce = emptyVectorArray("normal_force");
  auto tangentialForce = emptyVectorArray("tangential_force");
  auto overlap = vtkSmartPointer<vtkDoubleArray>::New();
  overlap->SetName("overlap");
  for (const auto& c : contacts) {
    const auto first = index.find(c.first);
    if (!first) continue;  // records name owned particles first; nothing to draw from otherwise
    const Vec3 end = c.wall >= 0 ? c.point : partnerCentre(p, index, *first, c);
    const vtkIdType ends[2] = {points->InsertNextPoint(p.position[*first].data()), points->InsertNextPoint(end.data())};
    lines->InsertNextCell(2, ends);
    normalForce->InsertNextTuple(c.normalForce.data());
    tangentialForce->InsertNextTuple(c.tangentialForce.data());
    overlap->InsertNextValue(c.overlap);
  }
  auto data = vtkSmartPointer<vtkPolyData>::New();
  data->SetPoints(points);
  data->SetLines(lines);
  data->GetCellData()->AddArray(normalForce);
  data->GetCellData()->AddArray(tangentialForce);
  data->GetCellData()->AddArray(overlap);
  return data;
}

}  // namespace dpm
