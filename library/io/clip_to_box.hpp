#pragma once
// Clipping of the polygons the 'vtk' output draws to the simulation domain. A wall reports its surface as
// it is (a polygon wall whole, a plane as its cut through the domain, a cylinder as a tube as long as the
// domain's diagonal, or a square where a plane misses the domain); what the output draws is only the part
// inside the domain, so a wall that has moved out of it draws nothing.
#include <vector>

#include "core/box.hpp"
#include "core/vec.hpp"
#include "walls/wall.hpp"

namespace dpm {

// The part of the planar polygon `polygon` (its corners in order) inside `box`: Sutherland-Hodgman
// against the six faces. Corners within `tolerance` outside a face count as on it (a floor drawn on the
// domain's bottom face stays whole despite round-off); corners that coincide are merged. Fewer than three
// corners: the polygon is outside the box, or touches it along an edge or a corner only.
std::vector<Vec3> clipPolygonToBox(const std::vector<Vec3>& polygon, const Box& box, double tolerance);

// The mesh with every polygon clipped to `box`. Polygons entirely inside keep their shared points (the
// mesh stays connected where nothing was cut); cut polygons get points of their own.
SurfaceMesh clipMeshToBox(const SurfaceMesh& mesh, const Box& box);

// The relative tolerance clipMeshToBox uses: of the box's diagonal.
constexpr double kClipRelativeTolerance = 1e-9;

}  // namespace dpm
