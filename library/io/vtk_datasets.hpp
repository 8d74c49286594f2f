#pragma once
// What the 'vtk' output draws, as VTK data sets: particles, walls and the contact network of one moment.
// Names, units and meanings of every array: docs/output-layout.md.
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkUnstructuredGrid.h>

#include <vector>

#include "engine/contact_record.hpp"
#include "particles/particle_store.hpp"

namespace dpm {

class Simulation;

// Contacts with overlap > 0 of each owned particle (store order), with particles and walls.
std::vector<int> coordinationNumbers(const ParticleStore& p, const std::vector<ContactRecord>& contacts);

// Owned particles as points with a vertex cell each; `coordination` in store order.
vtkSmartPointer<vtkUnstructuredGrid> particleGrid(const ParticleStore& p, const std::vector<int>& coordination);
// Every wall's surface at its current position, clipped to the domain (io/clip_to_box.hpp): a wall outside
// the domain has no cells.
vtkSmartPointer<vtkPolyData> wallSurfaces(const Simulation& s);
// One line per contact record: between the two centres, or from the centre to the contact point for a
// wall. A partner across a periodic face is drawn at its periodic image, next to the first particle.
vtkSmartPointer<vtkPolyData> contactNetwork(const ParticleStore& p, const std::vector<ContactRecord>& contacts);

}  // namespace dpm
