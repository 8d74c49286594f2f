#pragma once
// What a coarse-graining stage sums over particles and contacts at each grid point (the additive densities,
// which time averaging averages), and the fields derived from those sums (velocity, stresses, gradients...).
//
// Signs and definitions (docs/coarse-graining.md): stresses are compressive positive, as in granular mechanics;
//   kinetic stress  sigma_k = sum m v v phi - rho V V            (V = j / rho, the coarse-grained velocity)
//   contact stress  sigma_c = sum l (x) f  int_0^1 phi(x - r(s)) ds   along the branch l = r_first - r_second
//                   (to the contact point for a contact with a body outside the group: a wall, a held particle,
//                   a particle of a species not coarse-grained), the force f on `first`
//   interaction force density t = sum over the contacts with bodies outside the group of f phi(x - contact point)
// so that the momentum balance reads d(rho V)/dt + div(rho V V) = -div(sigma_k + sigma_c) + rho g + t.
#include <string>
#include <vector>

#include "cg/cg_grid.hpp"
#include "cg/cg_kernel.hpp"
#include "cg/cg_snapshot.hpp"

namespace dpm {

class CgCylinder;

// The additive sums; each stage keeps only those its fields need.
enum class CgSum { Number, Mass, Volume, Momentum, MomentumFlux, ContactStress, BoundaryForce, MassGradient,
                   MomentumGradient, Fabric, DiameterMoments, SpeciesVolume, Count };

// Where each sum lives in a point's block of doubles.
class CgLayout {
 public:
  CgLayout(const std::vector<CgSum>& sums, int speciesCount);
  bool has(CgSum s) const { return offset_[static_cast<int>(s)] >= 0; }
  int offset(CgSum s) const { return offset_[static_cast<int>(s)]; }
  int stride() const { return stride_; }
  bool needsContacts() const { return has(CgSum::ContactStress) || has(CgSum::BoundaryForce) || has(CgSum::Fabric); }

 private:
  int offset_[static_cast<int>(CgSum::Count)];
  int stride_ = 0;
};

// The sums at one grid point.
struct CgPointSums {
  const double* sums;
  const CgLayout& layout;
  double at(CgSum sum, int k = 0) const { return sums[layout.offset(sum) + k]; }
};

struct CgFieldInfo {
  std::string name;
  int components;      // 1, 3 (x, y, z), 9 (xx, xy, xz, yx, ...), 4 (diameter moments) or -1: one per species
  std::string unit;
  std::string description;
  std::vector<CgSum> sums;  // what it is computed from
  bool needsGradient;
  // Its `components` values at a point from the sums there (averaged in time, divided by the averaged extent).
  void (*derive)(const CgPointSums& p, double* out, int components);
};
const std::vector<CgFieldInfo>& cgFieldCatalog();
const CgFieldInfo* findCgField(const std::string& name);

// The particles a set of sums is taken over: free particles of the listed species (held ones are boundary).
struct CgGroup {
  std::string name;              // "" for all the stage's species, else the species' name
  std::vector<char> hasSpecies;  // by species index
};

// Adds one snapshot's sums at every grid point to `sums` (points x stride doubles).
void accumulateCg(const CgSnapshot& snapshot, const CgGroup& group, const CgGrid& grid, const CgKernel& kernel,
                  const CgLayout& layout, std::vector<double>& sums);
// The same on a cylindrical stage's grid (cg_cylinder.hpp, cg_cylindrical_sums.cpp): `grid` is its (r, theta, z)
// grid; the sums are divided and rotated by CgCylinder::finishSums when a frame closes.
void accumulateCgCylindrical(const CgSnapshot& snapshot, const CgGroup& group, const CgCylinder& cylinder,
                             const CgGrid& grid, const CgKernel& kernel, const CgLayout& layout,
                             std::vector<double>& sums);

// A derived field's values, points x components, from summed densities that are already averaged in time
// and divided by the averaged extent.
std::vector<double> deriveCgField(const CgFieldInfo& field, const std::vector<double>& sums, const CgLayout& layout,
                                  long points, int speciesCount);

}  // namespace dpm
