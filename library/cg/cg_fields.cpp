#include "cg/cg_fields.hpp"

#include <cmath>
#include <numbers>

#include "cg/cg_terms.hpp"

namespace dpm {
namespace {

int componentsOf(CgSum s, int speciesCount) {
  switch (s) {
    case CgSum::Number: case CgSum::Mass: case CgSum::Volume: return 1;
    case CgSum::Momentum: case CgSum::BoundaryForce: case CgSum::MassGradient: return 3;
    case CgSum::MomentumFlux: case CgSum::ContactStress: case CgSum::MomentumGradient: case CgSum::Fabric: return 9;
    case CgSum::DiameterMoments: return 4;
    case CgSum::SpeciesVolume: return speciesCount;
    case CgSum::Count: break;
  }
  return 0;
}

using S = CgSum;
const std::vector<CgSum> kKinetic = {S::Mass, S::Momentum, S::MomentumFlux};
const std::vector<CgSum> kStress = {S::Mass, S::Momentum, S::MomentumFlux, S::ContactStress};
const std::vector<CgSum> kGradient = {S::Mass, S::Momentum, S::MassGradient, S::MomentumGradient};

using P = CgPointSums;

double ratio(double a, double b) { return b > 0 ? a / b : 0.0; }

void copy(const P& p, CgSum sum, double* out, int n) {
  for (int a = 0; a < n; ++a) out[a] = p.at(sum, a);
}

void kineticStress(const P& p, double* out) {
  const double rho = p.at(S::Mass);
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b)
      out[3 * a + b] = p.at(S::MomentumFlux, 3 * a + b) - ratio(p.at(S::Momentum, a) * p.at(S::Momentum, b), rho);
}

void totalStress(const P& p, double* out) {
  kineticStress(p, out);
  for (int k = 0; k < 9; ++k) out[k] += p.at(S::ContactStress, k);
}

// t:t of the deviator t of m's symmetric part.
double deviatorSquared(const double* m) {
  const double mean = (m[0] + m[4] + m[8]) / 3;
  double sum = 0;
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) {
      const double t = 0.5 * (m[3 * a + b] + m[3 * b + a]) - (a == b ? mean : 0.0);
      sum += t * t;
    }
  return sum;
}

// p = trace / 3 and |tau| = sqrt(tau:tau / 2), tau the deviator of the symmetric part.
struct Invariants {
  double pressure, deviatoric;
};
Invariants stressInvariants(const P& p) {
  double sigma[9];
  totalStress(p, sigma);
  return {(sigma[0] + sigma[4] + sigma[8]) / 3, std::sqrt(0.5 * deviatorSquared(sigma))};
}

void velocityGradient(const P& p, double* out) {
  const double rho = p.at(S::Mass);
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b)
      out[3 * a + b] = ratio(p.at(S::MomentumGradient, 3 * a + b) - ratio(p.at(S::Momentum, a), rho) * p.at(S::MassGradient, b), rho);
}

void strainRate(const P& p, double* out) {
  double L[9];
  velocityGradient(p, L);
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) out[3 * a + b] = 0.5 * (L[3 * a + b] + L[3 * b + a]);
}

}  // namespace

const std::vector<CgFieldInfo>& cgFieldCatalog() {
  static const std::vector<CgFieldInfo> catalog = {
      {"number_density", 1, "1/m^3", "particles per volume, sum phi", {S::Number}, false,
       [](const P& p, double* o, int) { o[0] = p.at(S::Number); }},
      {"volume_fraction", 1, "1", "solid volume per volume, sum V phi", {S::Volume}, false,
       [](const P& p, double* o, int) { o[0] = p.at(S::Volume); }},
      {"density", 1, "kg/m^3", "mass per volume rho = sum m phi", {S::Mass}, false,
       [](const P& p, double* o, int) { o[0] = p.at(S::Mass); }},
      {"momentum", 3, "kg/(m^2 s)", "momentum density j = sum m v phi", {S::Momentum}, false,
       [](const P& p, double* o, int n) { copy(p, S::Momentum, o, n); }},
      {"velocity", 3, "m/s", "V = j / rho (0 where rho = 0)", {S::Mass, S::Momentum}, false,
       [](const P& p, double* o, int) {
         for (int a = 0; a < 3; ++a) o[a] = ratio(p.at(S::Momentum, a), p.at(S::Mass));
       }},
      {"kinetic_stress", 9, "Pa", "sum m v v phi - rho V V, compressive positive", kKinetic, false,
       [](const P& p, double* o, int) { kineticStress(p, o); }},
      {"contact_stress", 9, "Pa", "sum l f int phi ds along the branch vectors, compressive positive",
       {S::ContactStress}, false, [](const P& p, double* o, int n) { copy(p, S::ContactStress, o, n); }},
      {"stress", 9, "Pa", "kinetic + contact stress, compressive positive", kStress, false,
       [](const P& p, double* o, int) { totalStress(p, o); }},
      {"pressure", 1, "Pa", "p = trace(stress) / 3", kStress, false,
       [](const P& p, double* o, int) { o[0] = stressInvariants(p).pressure; }},
      {"deviatoric_stress", 1, "Pa", "|tau| = sqrt(tau:tau / 2), tau the deviator of the stress's symmetric part",
       kStress, false, [](const P& p, double* o, int) { o[0] = stressInvariants(p).deviatoric; }},
      {"stress_ratio", 1, "1", "mu = |tau| / p (0 where p <= 0)", kStress, false,
       [](const P& p, double* o, int) {
         const Invariants i = stressInvariants(p);
         o[0] = ratio(i.deviatoric, i.pressure);
       }},
      {"interaction_force", 3, "N/m^3",
       "force density from bodies outside the group (walls, held particles, other species) at the contact points",
       {S::BoundaryForce}, false, [](const P& p, double* o, int n) { copy(p, S::BoundaryForce, o, n); }},
      {"velocity_gradient", 9, "1/s", "L_ab = dV_a/dx_b = (dj_a/dx_b - V_a drho/dx_b) / rho, analytic kernel gradients",
       kGradient, true, [](const P& p, double* o, int) { velocityGradient(p, o); }},
      {"strain_rate", 9, "1/s", "D = (L + L^T) / 2", kGradient, true,
       [](const P& p, double* o, int) { strainRate(p, o); }},
      {"shear_rate", 1, "1/s", "sqrt(2 D':D'), D' the deviator of D (simple shear dv_x/dz = g gives g)", kGradient,
       true,
       [](const P& p, double* o, int) {
         double D[9];
         strainRate(p, D);
         o[0] = std::sqrt(2 * deviatorSquared(D));
       }},
      {"granular_temperature", 1, "m^2/s^2", "trace(kinetic stress) / (3 rho)", kKinetic, false,
       [](const P& p, double* o, int) {
         double sigma[9];
         kineticStress(p, sigma);
         o[0] = ratio(sigma[0] + sigma[4] + sigma[8], 3 * p.at(S::Mass));
       }},
      {"fabric", 9, "1", "sum over particles of V phi sum over their contacts n n (trace: volume fraction x coordination)",
       {S::Fabric}, false, [](const P& p, double* o, int n) { copy(p, S::Fabric, o, n); }},
      {"diameter_moments", 4, "m, m^2, m^3, m^4", "number-weighted local moments <d>, <d^2>, <d^3>, <d^4>",
       {S::Number, S::DiameterMoments}, false,
       [](const P& p, double* o, int) {
         for (int a = 0; a < 4; ++a) o[a] = ratio(p.at(S::DiameterMoments, a), p.at(S::Number));
       }},
      {"species_volume_fraction", -1, "1", "solid volume fraction of each species", {S::SpeciesVolume}, false,
       [](const P& p, double* o, int n) { copy(p, S::SpeciesVolume, o, n); }},
      {"species_fraction", -1, "1", "each species' share of the local solid volume, nu_s / nu (0 where nu = 0)",
       {S::Volume, S::SpeciesVolume}, false,
       [](const P& p, double* o, int n) {
         for (int a = 0; a < n; ++a) o[a] = ratio(p.at(S::SpeciesVolume, a), p.at(S::Volume));
       }},
  };
  return catalog;
}

const CgFieldInfo* findCgField(const std::string& name) {
  for (const auto& f : cgFieldCatalog())
    if (f.name == name) return &f;
  return nullptr;
}

CgLayout::CgLayout(const std::vector<CgSum>& sums, int speciesCount) {
  for (int& o : offset_) o = -1;
  for (CgSum s : sums)
    if (!has(s)) {
      offset_[static_cast<int>(s)] = stride_;
      stride_ += componentsOf(s, speciesCount);
    }
}

double cgSphereVolume(double r) { return 4.0 / 3.0 * std::numbers::pi * r * r * r; }

std::vector<double> cgContactDirections(const CgSnapshot& snap, const std::vector<char>& in) {
  std::vector<double> nn(9 * snap.size(), 0.0);
  for (const CgContact& c : snap.contacts)
    for (const long end : {c.first, c.second}) {
      if (end < 0 || !in[static_cast<std::size_t>(end)]) continue;
      double* t = nn.data() + 9 * end;
      for (int a = 0; a < 3; ++a)
        for (int e = 0; e < 3; ++e) t[3 * a + e] += c.normal[a] * c.normal[e];
    }
  return nn;
}

void accumulateCg(const CgSnapshot& snap, const CgGroup& group, const CgGrid& grid, const CgKernel& kernel,
                  const CgLayout& layout, std::vector<double>& sums) {
  const int stride = layout.stride();
  const double reach = kernel.cutoff();
  std::vector<char> in(snap.size());
  for (std::size_t i = 0; i < snap.size(); ++i)
    in[i] = !snap.held[i] && group.hasSpecies[static_cast<std::size_t>(snap.species[i])] &&
            grid.inAveragedRange(snap.position[i]);
  const CgOffsets o(layout);
  const bool gradient = o.gradient();
  const std::vector<double> directions = o.fabric >= 0 ? cgContactDirections(snap, in) : std::vector<double>{};
  int axisOf[3] = {0, 0, 0};
  for (int k = 0; k < grid.dims(); ++k) axisOf[k] = grid.axes()[static_cast<std::size_t>(k)].axis;

  for (std::size_t i = 0; i < snap.size(); ++i) {
    if (!in[i]) continue;
    const double dia = 2 * snap.radius[i];
    const Vec3& v = snap.velocity[i];
    const CgParticleTerms terms{snap.mass[i], cgSphereVolume(snap.radius[i]),
                                {dia, dia * dia, dia * dia * dia, dia * dia * dia * dia}, snap.species[i],
                                {v[0], v[1], v[2]}, o.fabric >= 0 ? directions.data() + 9 * i : nullptr};
    grid.forEachNear(snap.position[i], reach, [&](long point, const double* d, double r2) {
      const double phi = kernel.value(r2);
      double* s = sums.data() + point * stride;
      if (phi != 0) addCgValue(s, o, terms, phi);
      if (gradient) {
        const double g = kernel.gradientOverR(r2);
        if (g == 0) return;
        for (int k = 0; k < grid.dims(); ++k) addCgGradient(s, o, terms, axisOf[k], g * d[k]);  // d/dx_b of phi(x - x_i)
      }
    });
  }
  const int oC = layout.offset(S::ContactStress), oB = layout.offset(S::BoundaryForce);
  if (oC < 0 && oB < 0) return;
  CgBranch br;
  for (const CgContact& c : snap.contacts) {
    if (!cgBranchOf(c, in, br)) continue;
    const Vec3 &start = br.start, &end = br.end, &force = br.force;
    const Vec3 branch = start - end;
    if (oC >= 0) {
      double b[3];
      for (int k = 0; k < grid.dims(); ++k) b[k] = end[axisOf[k]] - start[axisOf[k]];
      grid.forEachNearSegment(start, end, reach, [&](long point, const double* p) {
        const double w = kernel.lineIntegral(p, b);
        if (w == 0) return;
        double* s = sums.data() + point * stride + oC;
        for (int a = 0; a < 3; ++a)
          for (int e = 0; e < 3; ++e) s[3 * a + e] += branch[a] * force[e] * w;
      });
    }
    if (oB >= 0 && !br.pair)
      grid.forEachNear(c.point, reach, [&](long point, const double*, double r2) {
        const double phi = kernel.value(r2);
        double* s = sums.data() + point * stride + oB;
        for (int a = 0; a < 3; ++a) s[a] += force[a] * phi;
      });
  }
}

std::vector<double> deriveCgField(const CgFieldInfo& f, const std::vector<double>& sums, const CgLayout& layout,
                                  long points, int speciesCount) {
  const int n = f.components < 0 ? speciesCount : f.components;
  std::vector<double> out(static_cast<std::size_t>(points * n));
  for (long k = 0; k < points; ++k) f.derive({sums.data() + k * layout.stride(), layout}, out.data() + k * n, n);
  return out;
}

}  // namespace dpm
