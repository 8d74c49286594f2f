#pragma once
// Insertion 'rough_base': a bed of particles on a surface (a plane, an annulus of it, or the inside of a
// cylinder), for rough chute bases, shear-cell bottoms and rough drum walls. Its species must be held
// (`motions`: fixed, or rigid for a turning drum), since the bed is not meant to move under the flow.
namespace dpm {

class Catalog;

void registerRoughBase(Catalog& catalog);

}  // namespace dpm
