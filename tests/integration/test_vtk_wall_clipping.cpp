// The 'vtk' output draws walls clipped to the domain: a gate that moves out of the domain stops being drawn,
// and the walls series keeps a file for every snapshot (with no cells once nothing is inside), so that
// ParaView's time series stays whole.
#include <gtest/gtest.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkIdList.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkXMLPolyDataReader.h>

#include <fstream>
#include <regex>
#include <sstream>

#include "case_helpers.hpp"
#include "vtk_files.hpp"
#include "engine/run_loop.hpp"

using namespace dpm;
namespace fs = std::filesystem;
using dpm::test::pvdEntries;
using dpm::test::readPolyData;

namespace {

// Area of the cells of wall `wall` (Newell's formula per polygon) and whether every point lies in the box.
struct Drawn {
  int cells = 0;
  double area = 0;
  bool inside = true;
};
Drawn drawnWall(vtkPolyData* data, int wall, const Box& box) {
  Drawn d;
  vtkDataArray* index = data->GetCellData()->GetArray("wall");
  auto ids = vtkSmartPointer<vtkIdList>::New();
  for (vtkIdType c = 0; c < data->GetNumberOfCells(); ++c) {
    if (static_cast<int>(index->GetTuple1(c)) != wall) continue;
    ++d.cells;
    data->GetCellPoints(c, ids);
    Vec3 sum = Vec3::Zero();
    for (vtkIdType k = 0; k < ids->GetNumberOfIds(); ++k) {
      Vec3 a, b;
      data->GetPoint(ids->GetId(k), a.data());
      data->GetPoint(ids->GetId((k + 1) % ids->GetNumberOfIds()), b.data());
      sum += a.cross(b);
      const double slack = 1e-9;
      d.inside = d.inside && (a.array() >= box.min.array() - slack).all() && (a.array() <= box.max.array() + slack).all();
    }
    d.area += 0.5 * sum.norm();
  }
  return d;
}

// A 0.1 m box; wall 0 an inclined plane x + z = 0.1 (its cut through the box: 0.1 m wide in y, 0.1 sqrt(2) m
// long), wall 1 a square gate 0.2 m wide at z = 0.05, larger than the box, rising at 10 m/s: it leaves the
// box at t = 0.005 s. Snapshots every 2 ms: the gate is drawn at 0, 2 and 4 ms, not at 6, 8 and 10 ms.
const char* kGateCase = R"(
simulation: {end_time: 0.01, time_step: 1e-4, domain: {min: [0, 0, 0], max: [0.1, 0.1, 0.1]}}
species: [{name: s, density: 1000}]
contact_laws: [{normal: {type: linear_spring_dashpot, stiffness: 100}}]
particles: [{type: particle, species: s, radius: 0.005, position: [0.02, 0.05, 0.02]}]
walls:
  - {type: plane, species: s, point: [0.1, 0, 0], normal: [-1, 0, -1]}
  - {type: polygon, species: s, corners: [[-0.05, -0.05, 0.05], [0.15, -0.05, 0.05], [0.15, 0.15, 0.05], [-0.05, 0.15, 0.05]],
     velocity: [0, 0, 10]}
outputs: [{type: vtk, interval: 2 ms}]
)";

}  // namespace

TEST(VtkWallClipping, GateThatLeavesTheDomainIsNoLongerDrawn) {
  const test::ScratchFolder scratch("vtk_wall_clipping");
  const fs::path& folder = scratch.path();
  RunPlan plan = test::planFromYaml("gate", kGateCase);
  runToEnd(plan, folder, RunOptions{});
  const Box domain{Vec3(0, 0, 0), Vec3(0.1, 0.1, 0.1)};

  const auto walls = pvdEntries(folder / "walls.pvd");
  ASSERT_EQ(walls.size(), 6u) << "a walls file for every snapshot, also those with nothing to draw";
  for (const auto& [time, file] : walls) {
    const auto data = readPolyData(folder / file);
    const Drawn plane = drawnWall(data, 0, domain), gate = drawnWall(data, 1, domain);
    EXPECT_EQ(plane.cells, 1) << file;
    EXPECT_NEAR(plane.area, 0.1 * 0.1 * std::sqrt(2.0), 1e-12) << file << ": the plane's cross-section of the box";
    EXPECT_TRUE(plane.inside) << file;
    if (time < 0.005) {
      EXPECT_EQ(gate.cells, 2) << file << ": a polygon wall is drawn as the two triangles of its fan";
      EXPECT_NEAR(gate.area, 0.01, 1e-12) << file << ": the gate clipped to the box's cross-section";
      EXPECT_TRUE(gate.inside) << file;
    } else {
      EXPECT_EQ(gate.cells, 0) << file << " at t = " << time << " s: the gate is above the domain";
    }
  }
}

TEST(VtkWallClipping, NothingInsideGivesAnEmptyFileInTheSeries) {
  // The gate alone: once it has left, the walls file has no points and no cells, and still reads.
  std::string yaml = kGateCase;
  yaml.replace(yaml.find("  - {type: plane"), yaml.find("  - {type: polygon") - yaml.find("  - {type: plane"), "");
  const test::ScratchFolder scratch("vtk_wall_clipping_empty");
  const fs::path& folder = scratch.path();
  RunPlan plan = test::planFromYaml("gate_alone", yaml);
  runToEnd(plan, folder, RunOptions{});
  const auto walls = pvdEntries(folder / "walls.pvd");
  ASSERT_EQ(walls.size(), 6u);
  ASSERT_TRUE(fs::exists(folder / walls.back().second));
  const auto last = readPolyData(folder / walls.back().second);
  EXPECT_EQ(last->GetNumberOfCells(), 0);
  EXPECT_EQ(last->GetNumberOfPoints(), 0);
  ASSERT_NE(last->GetCellData()->GetArray("wall"), nullptr) << "the arrays are declared even when empty";
  EXPECT_EQ(readPolyData(folder / walls.front().second)->GetNumberOfCells(), 2) << "the gate's two triangles at t = 0";
}
