// The settling case's VTK output opens in ParaView terms: the .pvd lists every snapshot, and each file
// is readable by VTK's own readers with the documented arrays.
#include <gtest/gtest.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLPolyDataReader.h>
#include <vtkXMLUnstructuredGridReader.h>

#include <fstream>
#include <regex>
#include <sstream>

#include "case_helpers.hpp"
#include "vtk_files.hpp"
#include "engine/run_loop.hpp"

using namespace dpm;
namespace fs = std::filesystem;
using dpm::test::pvdEntries;

TEST(VtkOutput, SettlingSeriesIsCompleteAndReadable) {
  const test::ScratchFolder scratch("vtk_settling");
  const fs::path& folder = scratch.path();
  RunPlan plan = buildRun(loadCase((test::sourceDir() / "cases/settling.yaml").string()));
  RunOptions options;
  // 0.013 s at dt = 3.26e-6 s: snapshots at 0, 0.005 and 0.01 s; a --steps stop writes no final snapshot.
  options.maxSteps = 4000;
  runToEnd(plan, folder, options);

  const auto particles = pvdEntries(folder / "particles.pvd");
  ASSERT_EQ(particles.size(), 3u);
  std::size_t files = 0;
  for (const auto& entry : fs::directory_iterator(folder)) files += entry.path().extension() == ".vtu";
  EXPECT_EQ(files, particles.size()) << "every snapshot on disk is in the .pvd, once";
  for (std::size_t k = 1; k < particles.size(); ++k) EXPECT_GT(particles[k].first, particles[k - 1].first);

  for (const auto& [time, file] : particles) {
    auto reader = vtkSmartPointer<vtkXMLUnstructuredGridReader>::New();
    reader->SetFileName((folder / file).c_str());
    reader->Update();
    vtkUnstructuredGrid* grid = reader->GetOutput();
    ASSERT_EQ(grid->GetNumberOfPoints(), 1000) << file;
    ASSERT_EQ(grid->GetNumberOfCells(), 1000) << file;
    EXPECT_EQ(grid->GetCellType(0), VTK_VERTEX);
    for (const char* name : {"radius", "velocity", "angular_velocity", "species", "id", "force"})
      EXPECT_NE(grid->GetPointData()->GetArray(name), nullptr) << file << " lacks " << name;
    EXPECT_EQ(grid->GetPointData()->GetArray("velocity")->GetNumberOfComponents(), 3);
  }

  const auto walls = pvdEntries(folder / "walls.pvd");
  ASSERT_EQ(walls.size(), particles.size());
  auto reader = vtkSmartPointer<vtkXMLPolyDataReader>::New();
  reader->SetFileName((folder / walls.back().second).c_str());
  reader->Update();
  EXPECT_EQ(reader->GetOutput()->GetNumberOfPolys(), 5);  // floor and four sides
}
