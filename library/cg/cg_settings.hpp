#pragma once
// A coarse-graining stage as the case declares it (type 'cg' under 'stages'; docs/coarse-graining.md).
#include <array>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "cg/cg_kernel.hpp"
#include "core/box.hpp"
#include "core/location.hpp"

namespace dpm {

class BuildContext;
class Diagnostics;
class Params;
class Spec;

enum class CgTimeMode { Instantaneous, Average, Smoothed };
enum class CgCoordinates { Cartesian, Cylindrical };

struct CgSettings {
  std::string file;  // base name of the stage's files in the run folder
  CgKernelType kernel = CgKernelType::Gaussian;
  double width = 0;             // m, when given as a length
  double widthInDiameters = 0;  // when given in mean particle diameters (of the first sample's particles)
  double cutoffInWidths = 3;    // the Gaussian's support, in widths
  CgCoordinates coordinates = CgCoordinates::Cartesian;
  std::vector<int> resolved;    // axes 0..2 with grid points (cylindrical: 0 = r, 1 = theta, 2 = z)
  std::vector<long> points;     // per resolved axis
  Box bounds;                   // the grid's extent (resolved) and the averaged range (the rest); cylindrical:
                                // the [r, theta, z] ranges (m, rad, m)
  // Cylindrical (cg_cylinder.hpp): z along axisDirection from axisPoint, theta from thetaZero towards
  // axisDirection x thetaZero (unit vectors, thetaZero perpendicular to the axis).
  Vec3 axisPoint = Vec3::Zero(), axisDirection = Vec3::UnitZ(), thetaZero = Vec3::UnitX();
  bool axialPeriodic = false;         // the domain is periodic along the axis: z wraps with ...
  double axialPeriod = 0, axialPeriodStart = 0;  // ... this period from this z
  Box domain;                   // the simulation's (periods and where they start)
  std::array<bool, 3> periodic{{false, false, false}};
  std::vector<char> hasSpecies;  // by species index
  std::vector<std::string> speciesNames;  // all of the case's, by index
  bool perSpecies = false;
  std::vector<std::string> fields;
  CgTimeMode mode = CgTimeMode::Average;
  double start = 0, end = 0;  // s: the samples taken
  double window = 0;          // s: one averaged frame per window (0: one frame over [start, end])
  double runEnd = std::numeric_limits<double>::infinity();  // s: the case's end time
  double timeWidth = 0;       // s: mode smoothed, the temporal Gaussian's standard deviation ...
  double timeCutoffInWidths = 3;  // ... cut at this many of them
  double frameInterval = 0;   // s: mode smoothed, the spacing of the frames' times from start
  bool hdf5 = true, vtk = false, csv = false, png = false;
  double memoryBudgetBytes = 0;  // what its sums and a frame may take (BuildContext's; 0: unknown)
  SourceLocation where, fieldsWhere, widthWhere;
};

// Declares the stage's keys (the sampling schedule keys too).
void declareCgKeys(Spec& s);
// Reads and checks them; throws CaseError naming the key.
CgSettings readCgSettings(const Params& p, const BuildContext& context);

// The cylindrical keys (coordinates: cylindrical; cg_cylinder_settings.cpp).
void declareCgCylinderKeys(Spec& s);
// Sets the axis, `resolved` and `bounds` of a cylindrical stage; refuses the Cartesian grid's keys. `average`:
// the key's value.
void readCgCylinderGeometry(const Params& p, const BuildContext& context, const std::string& average, CgSettings& s,
                            Diagnostics& errors);
// Refuses the cylindrical keys in a Cartesian stage.
void refuseCgCylinderKeys(const Params& p, Diagnostics& errors);
// The names of a stage's axes: x, y, z or r, theta, z.
const char* cgAxisName(const CgSettings& s, int axis);
// Its coordinate's unit: m, or rad for theta.
const char* cgAxisUnit(const CgSettings& s, int axis);

}  // namespace dpm
