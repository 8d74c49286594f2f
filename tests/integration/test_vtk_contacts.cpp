// The 'vtk' output's particle arrays and contact network, read back by VTK's own readers and checked
// against contacts counted independently: by brute force over the particle positions in the file.
#include <gtest/gtest.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLPolyDataReader.h>
#include <vtkXMLUnstructuredGridReader.h>

#include <array>
#include <fstream>
#include <map>
#include <set>

#include "case_helpers.hpp"
#include "vtk_files.hpp"
#include "engine/run_loop.hpp"
#include "packing_case.hpp"

using namespace dpm;
namespace fs = std::filesystem;
using dpm::test::readPolyData;

namespace {

struct Particles {
  std::vector<Vec3> position;
  std::vector<double> radius;
  std::vector<int> coordination;
};

Particles readParticles(const fs::path& file) {
  auto reader = vtkSmartPointer<vtkXMLUnstructuredGridReader>::New();
  reader->SetFileName(file.c_str());
  reader->Update();
  vtkUnstructuredGrid* grid = reader->GetOutput();
  Particles p;
  vtkDataArray* radius = grid->GetPointData()->GetArray("radius");
  vtkDataArray* coordination = grid->GetPointData()->GetArray("coordination");
  if (!radius || !coordination) return p;
  for (vtkIdType k = 0; k < grid->GetNumberOfPoints(); ++k) {
    Vec3 x;
    grid->GetPoint(k, x.data());
    p.position.push_back(x);
    p.radius.push_back(radius->GetTuple1(k));
    p.coordination.push_back(static_cast<int>(coordination->GetTuple1(k)));
  }
  return p;
}

// Contacts of the packing's box, found by testing every pair and every wall: no neighbour search, no
// contact records, only the positions and radii the file holds.
struct BruteForce {
  std::vector<int> coordination;
  int pairs = 0, wallContacts = 0;
  double overlapSum = 0;
};

BruteForce countContacts(const Particles& p) {
  BruteForce b;
  const std::size_t n = p.position.size();
  b.coordination.assign(n, 0);
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = i + 1; j < n; ++j) {
      const double overlap = p.radius[i] + p.radius[j] - (p.position[i] - p.position[j]).norm();
      if (overlap <= 0) continue;
      ++b.coordination[i], ++b.coordination[j], ++b.pairs;
      b.overlapSum += overlap;
    }
    // The floor (z = 0) and the four sides (x, y = 0 and = box).
    const Vec3& x = p.position[i];
    for (double distance : {x.z(), x.x(), test::kPackingBox - x.x(), x.y(), test::kPackingBox - x.y()}) {
      const double overlap = p.radius[i] - distance;
      if (overlap <= 0) continue;
      ++b.coordination[i], ++b.wallContacts;
      b.overlapSum += overlap;
    }
  }
  return b;
}

}  // namespace

TEST(VtkContacts, ArraysCoordinationAndNetworkMatchABruteForceCount) {
  // 7,600 steps of 2e-5 s: snapshots at steps 0, 2500, 5000, 7500 and the final state at 7600.
  const test::ScratchFolder scratch("vtk_contacts_run");
  const fs::path& folder = scratch.path();
  RunPlan plan = test::planFromYaml("vtk_contacts",
                                    test::packingCase("[{type: vtk, every_steps: 2500, contacts: true}]", "0.152 s"));
  runToEnd(plan, folder, RunOptions{});

  int snapshotsWithContacts = 0;
  for (int k = 0; k < 5; ++k) {
    SCOPED_TRACE("snapshot " + std::to_string(k));
    char name[64];
    std::snprintf(name, sizeof name, "particles_%06d.vtu", k);
    auto reader = vtkSmartPointer<vtkXMLUnstructuredGridReader>::New();
    reader->SetFileName((folder / name).c_str());
    reader->Update();
    vtkPointData* arrays = reader->GetOutput()->GetPointData();
    std::set<std::string> names;
    for (int a = 0; a < arrays->GetNumberOfArrays(); ++a) names.insert(arrays->GetArrayName(a));
    EXPECT_EQ(names, (std::set<std::string>{"radius", "velocity", "angular_velocity", "species", "id", "force", "torque",
                                            "coordination"}));
    EXPECT_EQ(arrays->GetArray("torque")->GetNumberOfComponents(), 3);

    const Particles p = readParticles(folder / name);
    ASSERT_EQ(p.position.size(), 72u);
    const BruteForce expected = countContacts(p);
    EXPECT_EQ(p.coordination, expected.coordination);
    snapshotsWithContacts += expected.pairs > 20 && expected.wallContacts > 10;

    std::snprintf(name, sizeof name, "contacts_%06d.vtp", k);
    const auto network = readPolyData(folder / name);
    ASSERT_EQ(network->GetNumberOfLines(), expected.pairs + expected.wallContacts);
    vtkCellData* cells = network->GetCellData();
    ASSERT_NE(cells->GetArray("normal_force"), nullptr);
    ASSERT_NE(cells->GetArray("tangential_force"), nullptr);
    ASSERT_NE(cells->GetArray("overlap"), nullptr);
    EXPECT_EQ(cells->GetArray("normal_force")->GetNumberOfComponents(), 3);
    EXPECT_EQ(cells->GetArray("tangential_force")->GetNumberOfComponents(), 3);
    double overlapSum = 0;
    for (vtkIdType c = 0; c < network->GetNumberOfLines(); ++c) overlapSum += cells->GetArray("overlap")->GetTuple1(c);
    EXPECT_NEAR(overlapSum, expected.overlapSum, 1e-9 * expected.overlapSum + 1e-18);

    // Every line starts at a particle centre and ends at another centre (a pair, at the distance the
    // overlap says) or at the contact point (a wall, half the overlap inside the radius).
    std::map<std::array<double, 3>, std::size_t> centres;
    for (std::size_t i = 0; i < p.position.size(); ++i) centres[{p.position[i].x(), p.position[i].y(), p.position[i].z()}] = i;
    auto centreAt = [&](const Vec3& x) {
      const auto it = centres.find({x.x(), x.y(), x.z()});
      return it == centres.end() ? SIZE_MAX : it->second;
    };
    int pairLines = 0;
    for (vtkIdType c = 0; c < network->GetNumberOfCells(); ++c) {
      vtkIdType count;
      const vtkIdType* ends;
      network->GetCellPoints(c, count, ends);
      ASSERT_EQ(count, 2);
      Vec3 a, b;
      network->GetPoint(ends[0], a.data());
      network->GetPoint(ends[1], b.data());
      const std::size_t i = centreAt(a), j = centreAt(b);
      ASSERT_NE(i, SIZE_MAX) << "line " << c << " does not start at a particle centre";
      const double overlap = cells->GetArray("overlap")->GetTuple1(c);
      if (j != SIZE_MAX) {
        ++pairLines;
        EXPECT_NEAR((b - a).norm(), p.radius[i] + p.radius[j] - overlap, 1e-12);
      } else {
        EXPECT_NEAR((b - a).norm(), p.radius[i] - 0.5 * overlap, 1e-12);
      }
    }
    EXPECT_EQ(pairLines, expected.pairs);
  }
  EXPECT_GE(snapshotsWithContacts, 3) << "the packing must have contacts with particles and walls to test";

  std::size_t series = 0;
  std::ifstream pvd(folder / "contacts.pvd");
  for (std::string line; std::getline(pvd, line);) series += line.find("<DataSet") != std::string::npos;
  EXPECT_EQ(series, 5u);
}

TEST(VtkContacts, PartnerAcrossAPeriodicFaceIsDrawnAtItsImage) {
  // Two particles of different radii touching across the periodic x faces (overlap 0.1 um, within the
  // tolerance for overlaps at the start): the line must go to the image of the second particle, next to
  // the first, not across the domain to the original.
  const std::string text = R"(simulation:
  end_time: 1 ms
  time_step: 1e-6 s
  domain: {min: [0, 0, 0], max: [10 mm, 4 mm, 4 mm]}
species:
  - {name: g, density: 2500}
contact_laws:
  - normal: {type: linear_spring_dashpot, stiffness: 1000}
particles:
  - {type: particle, species: g, radius: 0.5 mm, position: [0.4 mm, 2 mm, 2 mm]}
  - {type: particle, species: g, radius: 0.3 mm, position: [9.6001 mm, 2 mm, 2 mm]}
boundaries:
  - {type: periodic, axis: x}
outputs:
  - {type: vtk, every_steps: 1, contacts: true}
)";
  const test::ScratchFolder scratch("vtk_periodic_run");
  const fs::path& folder = scratch.path();
  RunPlan plan = test::planFromYaml("vtk_periodic", text);
  RunOptions options;
  options.maxSteps = 0;  // the initial state only
  runToEnd(plan, folder, options);

  const Particles p = readParticles(folder / "particles_000000.vtu");
  ASSERT_EQ(p.position.size(), 2u);
  EXPECT_EQ(p.coordination, (std::vector<int>{1, 1}));
  const auto network = readPolyData(folder / "contacts_000000.vtp");
  ASSERT_EQ(network->GetNumberOfLines(), 1);
  Vec3 a, b;
  network->GetPoint(0, a.data());
  network->GetPoint(1, b.data());
  const double overlap = network->GetCellData()->GetArray("overlap")->GetTuple1(0);
  EXPECT_NEAR(overlap, 0.1e-6, 1e-12);
  // The line starts at one centre and ends at the image of the other, one domain length (10 mm) away
  // from the original, so that its length is the centre distance of the touching pair.
  const Vec3 left(0.4e-3, 2e-3, 2e-3), right(9.6001e-3, 2e-3, 2e-3), shift(10e-3, 0, 0);
  const bool fromLeft = (a - left).norm() < 1e-15;
  EXPECT_TRUE(fromLeft || (a - right).norm() < 1e-15) << "the line starts at " << a.transpose();
  const Vec3 image = fromLeft ? Vec3(right - shift) : Vec3(left + shift);
  EXPECT_LT((b - image).norm(), 1e-12) << "the line ends at " << b.transpose();
  EXPECT_NEAR((b - a).norm(), 0.8e-3 - overlap, 1e-12);
}
