#pragma once
// A small packing settling in a box: 72 glass beads on a lattice with random velocities, falling onto a
// frictional floor between four frictionless side walls (their own species, a law without tangential
// force). At rest after about 0.15 s; the tests of outputs use it for contacts of every kind.
#include <string>

namespace dpm::test {

inline constexpr double kPackingBox = 5e-3;  // m, side of the square box

// `outputs`: the YAML list of outputs, e.g. "[{type: vtk, every_steps: 100}]".
inline std::string packingCase(const std::string& outputs, const std::string& endTime = "0.3 s") {
  return R"(simulation:
  end_time: )" + endTime + R"(
  time_step: 2e-5 s
  gravity: [0, 0, -9.81]
  domain: {min: [0, 0, 0], max: [5 mm, 5 mm, 14 mm]}
  seed: 3
species:
  - {name: glass, density: 2500}
  - {name: smooth, density: 2500}
contact_laws:
  - species: [glass, glass]
    normal: {type: linear_spring_dashpot, restitution: 0.2, contact_duration: 5e-4 s}
    tangential: {type: linear_coulomb, stiffness: 5, friction: 0.5}
  - species: [glass, smooth]
    normal: {type: linear_spring_dashpot, restitution: 0.2, contact_duration: 5e-4 s}
particles:
  - {type: lattice, species: [glass], radius: {type: uniform, min: 0.4 mm, max: 0.5 mm}, spacing: 1.05 mm,
     region: {min: [0.5 mm, 0.5 mm, 0.5 mm], max: [4.5 mm, 4.5 mm, 9 mm]}, random_velocity: 0.05}
walls:
  - {type: plane, species: glass, point: [0, 0, 0], normal: [0, 0, 1]}
  - {type: plane, species: smooth, point: [0, 0, 0], normal: [1, 0, 0]}
  - {type: plane, species: smooth, point: [5 mm, 0, 0], normal: [-1, 0, 0]}
  - {type: plane, species: smooth, point: [0, 0, 0], normal: [0, 1, 0]}
  - {type: plane, species: smooth, point: [0, 5 mm, 0], normal: [0, -1, 0]}
outputs: )" + outputs + "\n";
}

}  // namespace dpm::test
