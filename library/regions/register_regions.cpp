#include "registry/catalog.hpp"
#include "regions/region.hpp"

namespace dpm {

void registerBoxRegion(Catalog& catalog);
void registerSphereRegion(Catalog& catalog);
void registerCylinderRegion(Catalog& catalog);
void registerHalfSpaceRegion(Catalog& catalog);
void registerCombinedRegions(Catalog& catalog);
void registerInsideWallRegion(Catalog& catalog);

void registerRegions(Catalog& catalog) {
  catalog.kind("region", "a part of space that insertion fills and deletion empties; a map without 'type' is a box");
  registerBoxRegion(catalog);
  registerSphereRegion(catalog);
  registerCylinderRegion(catalog);
  registerHalfSpaceRegion(catalog);
  registerCombinedRegions(catalog);
  registerInsideWallRegion(catalog);
}

}  // namespace dpm
