// Output 'vtk': particles as points with a vertex cell each (.vtu), walls as surfaces (.vtp), and a
// .pvd time series for each, for ParaView.
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkIntArray.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkTypeInt64Array.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLPolyDataWriter.h>
#include <vtkXMLUnstructuredGridWriter.h>

#include <cstdio>
#include <optional>

#include "core/diagnostics.hpp"
#include "core/trigger.hpp"
#include "engine/build_context.hpp"
#include "engine/simulation.hpp"
#include "io/atomic_file.hpp"
#include "io/output.hpp"
#include "io/pvd_series.hpp"
#include "registry/factory.hpp"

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

vtkSmartPointer<vtkUnstructuredGrid> particleGrid(const ParticleStore& p) {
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
  for (std::size_t i = 0; i < n; ++i) {
    const auto k = static_cast<vtkIdType>(i);
    points->SetPoint(k, p.position[i].data());
    cells->InsertNextCell(1, &k);
    radius->SetValue(k, p.radius[i]);
    species->SetValue(k, p.species[i]);
    id->SetValue(k, static_cast<vtkTypeInt64>(p.id[i]));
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
  return grid;
}

vtkSmartPointer<vtkPolyData> wallSurfaces(const Simulation& s) {
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->SetDataTypeToDouble();
  auto polygons = vtkSmartPointer<vtkCellArray>::New();
  auto wallIndex = vtkSmartPointer<vtkIntArray>::New();
  wallIndex->SetName("wall");
  auto force = vtkSmartPointer<vtkDoubleArray>::New();
  force->SetName("force");
  force->SetNumberOfComponents(3);
  for (std::size_t w = 0; w < s.walls().size(); ++w) {
    const SurfaceMesh mesh = s.walls()[w]->surface(s.settings().domain);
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

template <class Writer, class Data>
void writeVtk(const std::filesystem::path& target, Data data) {
  const auto temporary = temporaryPathFor(target);
  auto writer = vtkSmartPointer<Writer>::New();
  writer->SetFileName(temporary.c_str());
  writer->SetInputData(data);
  writer->SetDataModeToAppended();
  if (writer->Write() != 1) throw RunError("VTK could not write '" + target.string() + "'");
  commitFile(temporary, target);
}

class VtkOutput final : public Output {
 public:
  VtkOutput(const Params& p, double endTime)
      : trigger_(p.has("every_steps") ? Trigger::everySteps(p.integer("every_steps"))
                                      : Trigger::everyTime(p.has("interval") ? p.real("interval") : endTime / 100)),
        particles_(p.boolean("particles")), walls_(p.boolean("walls")) {}

  void open(const std::filesystem::path& folder) override {
    folder_ = folder;
    if (particles_) particleSeries_.emplace(folder / "particles.pvd");
    if (walls_) wallSeries_.emplace(folder / "walls.pvd");
  }
  bool due(const Simulation& s) override {
    return trigger_.due(s.time(), s.steps(), s.settings().timeStep);
  }
  void write(const Simulation& s) override {
    if (s.steps() == lastStep_) return;
    lastStep_ = s.steps();
    char name[64];
    if (particleSeries_) {
      std::snprintf(name, sizeof name, "particles_%06d.vtu", count_);
      writeVtk<vtkXMLUnstructuredGridWriter>(folder_ / name, particleGrid(s.particles()));
      particleSeries_->add(s.time(), name);
    }
    if (wallSeries_ && !s.walls().empty()) {
      std::snprintf(name, sizeof name, "walls_%06d.vtp", count_);
      writeVtk<vtkXMLPolyDataWriter>(folder_ / name, wallSurfaces(s));
      wallSeries_->add(s.time(), name);
    }
    ++count_;
  }
  std::vector<std::filesystem::path> close(const Simulation& s) override {
    write(s);  // the final state, unless it was just written
    std::vector<std::filesystem::path> files;
    if (particleSeries_) files.push_back(particleSeries_->file());
    if (wallSeries_ && wallSeries_->size()) files.push_back(wallSeries_->file());
    return files;
  }

 private:
  Trigger trigger_;
  bool particles_, walls_;
  std::filesystem::path folder_;
  std::optional<PvdSeries> particleSeries_, wallSeries_;
  int count_ = 0;
  long lastStep_ = -1;
};

}  // namespace

void registerOutputs(Catalog& catalog) {
  catalog.kind("output", "results written while the simulation runs");
  Spec s("vtk", "VTK files for ParaView: particles (.vtu), walls (.vtp) and a .pvd time series of each");
  s.real("interval", Dimension::Time(), "simulated time between snapshots (default: end_time/100)")
      .optional()
      .in(Range::positive());
  s.integer("every_steps", "steps between snapshots, instead of 'interval'").optional().in(Range::atLeast(1));
  s.boolean("particles", "write particles").byDefault("true");
  s.boolean("walls", "write walls").byDefault("true");
  Factory<Output>::add(catalog, "output", std::move(s), [](const Params& p, BuildContext& context) {
    if (p.has("interval") && p.has("every_steps"))
      throw CaseError(p.whereOf("every_steps"), "give either 'interval' or 'every_steps', not both");
    return std::make_unique<VtkOutput>(p, context.endTime);
  });
}

}  // namespace dpm
