#include "registry/builtin.hpp"

#include "boundaries/boundary.hpp"
#include "contact/slots.hpp"
#include "insertion/file_insertion.hpp"
#include "insertion/inserter.hpp"
#include "insertion/rough_base.hpp"
#include "insertion/size_distribution.hpp"
#include "io/output.hpp"
#include "motion/held_motion.hpp"
#include "protocol/protocol.hpp"
#include "regions/region.hpp"
#include "registry/catalog.hpp"
#include "stages/stage.hpp"
#include "walls/wall.hpp"

namespace dpm {

void registerBuiltinComponents(Catalog& catalog) {
  registerNormalSlots(catalog);
  registerTangentialSlots(catalog);
  registerResistanceSlots(catalog);
  registerWalls(catalog);
  registerRegions(catalog);
  registerBoundaries(catalog);
  registerSizeDistributions(catalog);
  registerInserters(catalog);
  registerRoughBase(catalog);
  registerFileInsertion(catalog);
  registerHeldMotions(catalog);
  registerMeasurements(catalog);
  registerActions(catalog);
  registerActuators(catalog);
  registerOutputs(catalog);
  registerCsvOutputs(catalog);
  registerHdf5Output(catalog);
  registerStages(catalog);
  registerCgStage(catalog);
}

}  // namespace dpm
