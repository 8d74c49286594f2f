#include "registry/catalog.hpp"
#include "walls/wall.hpp"

namespace dpm {

void registerPlaneWall(Catalog& catalog);
void registerCylinderWall(Catalog& catalog);
void registerMeshWall(Catalog& catalog);
void registerPolygonWall(Catalog& catalog);
void registerAxisymmetricWall(Catalog& catalog);
void registerIntersectionWall(Catalog& catalog);

void registerWalls(Catalog& catalog) {
  catalog.kind("wall", "a surface that particles collide with; every wall can translate and rotate");
  registerPlaneWall(catalog);
  registerCylinderWall(catalog);
  registerMeshWall(catalog);
  registerPolygonWall(catalog);
  registerAxisymmetricWall(catalog);
  registerIntersectionWall(catalog);
}

}  // namespace dpm
