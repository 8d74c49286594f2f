#pragma once
// What one particle adds to the sums at one grid point, shared by the Cartesian accumulation (cg_fields.cpp) and
// the cylindrical one (cg_cylindrical_sums.cpp): the kernel's value phi there, and its derivative along one of the
// components the sums are kept in. Inline, so that the Cartesian loop compiles to what it was before the
// cylindrical one shared it.
#include <vector>

#include "cg/cg_fields.hpp"
#include "cg/cg_snapshot.hpp"

namespace dpm {

// Where each sum starts in a point's block (-1: not kept).
struct CgOffsets {
  int number, mass, volume, momentum, flux, massGradient, momentumGradient, diameters, speciesVolume, fabric;
  explicit CgOffsets(const CgLayout& l)
      : number(l.offset(CgSum::Number)), mass(l.offset(CgSum::Mass)), volume(l.offset(CgSum::Volume)),
        momentum(l.offset(CgSum::Momentum)), flux(l.offset(CgSum::MomentumFlux)),
        massGradient(l.offset(CgSum::MassGradient)), momentumGradient(l.offset(CgSum::MomentumGradient)),
        diameters(l.offset(CgSum::DiameterMoments)), speciesVolume(l.offset(CgSum::SpeciesVolume)),
        fabric(l.offset(CgSum::Fabric)) {}
  bool gradient() const { return massGradient >= 0 || momentumGradient >= 0; }
};

// One particle's quantities, its vectors and tensors in the components the sums are kept in.
struct CgParticleTerms {
  double mass, volume;
  double powers[4];       // d, d^2, d^3, d^4
  int species;
  double velocity[3];
  const double* fabric;   // 9 values: the sum of n (x) n over its contacts (read only when the fabric is kept)
};

inline void addCgValue(double* s, const CgOffsets& o, const CgParticleTerms& p, double phi) {
  const double m = p.mass;
  const double* v = p.velocity;
  if (o.number >= 0) s[o.number] += phi;
  if (o.mass >= 0) s[o.mass] += m * phi;
  if (o.volume >= 0) s[o.volume] += p.volume * phi;
  if (o.momentum >= 0)
    for (int a = 0; a < 3; ++a) s[o.momentum + a] += m * v[a] * phi;
  if (o.flux >= 0)
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) s[o.flux + 3 * a + b] += m * v[a] * v[b] * phi;
  if (o.diameters >= 0)
    for (int k = 0; k < 4; ++k) s[o.diameters + k] += phi * p.powers[k];
  if (o.speciesVolume >= 0) s[o.speciesVolume + p.species] += p.volume * phi;
  if (o.fabric >= 0)
    for (int a = 0; a < 9; ++a) s[o.fabric + a] += p.volume * p.fabric[a] * phi;
}

// dphi: the derivative of phi(x - x_i) at the point along component b.
inline void addCgGradient(double* s, const CgOffsets& o, const CgParticleTerms& p, int b, double dphi) {
  if (o.massGradient >= 0) s[o.massGradient + b] += p.mass * dphi;
  if (o.momentumGradient >= 0)
    for (int a = 0; a < 3; ++a) s[o.momentumGradient + 3 * a + b] += p.mass * p.velocity[a] * dphi;
}

double cgSphereVolume(double radius);

// Per particle, the sum of n (x) n over its contacts (each contact counted at both of its ends in the group),
// 9 values per particle, in Cartesian components.
std::vector<double> cgContactDirections(const CgSnapshot& snap, const std::vector<char>& in);

// A contact's branch within the group: centre to centre when both ends are in it, else from the one centre in
// it to the contact point (the other body is boundary); the force is the one on the body at `start`.
struct CgBranch {
  Vec3 start, end, force;
  bool pair;  // both ends in the group (else the contact adds to the boundary force)
};
inline bool cgBranchOf(const CgContact& c, const std::vector<char>& in, CgBranch& out) {
  const bool in1 = c.first >= 0 && in[static_cast<std::size_t>(c.first)];
  const bool in2 = c.second >= 0 && in[static_cast<std::size_t>(c.second)];
  if (!in1 && !in2) return false;
  out.start = in1 ? c.firstCentre : c.secondCentre;
  out.end = in1 && in2 ? c.secondCentre : c.point;
  out.force = in1 ? c.force : Vec3(-c.force);
  out.pair = in1 && in2;
  return true;
}

}  // namespace dpm
