#include "cg/cg_fields.hpp"

#include <cmath>
#include <numbers>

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

}  // namespace

const std::vector<CgFieldInfo>& cgFieldCatalog() {
  static const std::vector<CgFieldInfo> catalog = {
      {"number_density", 1, "1/m^3", "particles per volume, sum phi", {S::Number}, false, false},
      {"volume_fraction", 1, "1", "solid volume per volume, sum V phi", {S::Volume}, false, false},
      {"density", 1, "kg/m^3", "mass per volume rho = sum m phi", {S::Mass}, false, false},
      {"momentum", 3, "kg/(m^2 s)", "momentum density j = sum m v phi", {S::Momentum}, false, false},
      {"velocity", 3, "m/s", "V = j / rho (0 where rho = 0)", {S::Mass, S::Momentum}, false, false},
      {"kinetic_stress", 9, "Pa", "sum m v v phi - rho V V, compressive positive", kKinetic, false, false},
      {"contact_stress", 9, "Pa", "sum l f int phi ds along the branch vectors, compressive positive",
       {S::ContactStress}, true, false},
      {"stress", 9, "Pa", "kinetic + contact stress, compressive positive", kStress, true, false},
      {"pressure", 1, "Pa", "p = trace(stress) / 3", kStress, true, false},
      {"deviatoric_stress", 1, "Pa", "|tau| = sqrt(tau:tau / 2), tau the deviator of the stress's symmetric part",
       kStress, true, false},
      {"stress_ratio", 1, "1", "mu = |tau| / p (0 where p <= 0)", kStress, true, false},
      {"interaction_force", 3, "N/m^3",
       "force density from bodies outside the group (walls, held particles, other species) at the contact points",
       {S::BoundaryForce}, true, false},
      {"velocity_gradient", 9, "1/s", "L_ab = dV_a/dx_b = (dj_a/dx_b - V_a drho/dx_b) / rho, analytic kernel gradients",
       kGradient, false, true},
      {"strain_rate", 9, "1/s", "D = (L + L^T) / 2", kGradient, false, true},
      {"shear_rate", 1, "1/s", "sqrt(2 D':D'), D' the deviator of D (simple shear dv_x/dz = g gives g)", kGradient,
       false, true},
      {"granular_temperature", 1, "m^2/s^2", "trace(kinetic stress) / (3 rho)", kKinetic, false, false},
      {"fabric", 9, "1", "sum over particles of V phi sum over their contacts n n (trace: volume fraction x coordination)",
       {S::Fabric}, true, false},
      {"diameter_moments", 4, "m, m^2, m^3, m^4", "number-weighted local moments <d>, <d^2>, <d^3>, <d^4>",
       {S::Number, S::DiameterMoments}, false, false},
      {"species_volume_fraction", -1, "1", "solid volume fraction of each species", {S::SpeciesVolume}, false, false},
      {"species_fraction", -1, "1", "each species' share of the local solid volume, nu_s / nu (0 where nu = 0)",
       {S::Volume, S::SpeciesVolume}, false, false},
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

void accumulateCg(const CgSnapshot& snap, const CgGroup& group, const CgGrid& grid, const CgKernel& kernel,
                  const CgLayout& layout, double weight, std::vector<double>& sums) {
  const int stride = layout.stride();
  const double reach = kernel.cutoff();
  std::vector<char> in(snap.size());
  for (std::size_t i = 0; i < snap.size(); ++i)
    in[i] = !snap.held[i] && group.hasSpecies[static_cast<std::size_t>(snap.species[i])] &&
            grid.inAveragedRange(snap.position[i]);
  const int oN = layout.offset(S::Number), oM = layout.offset(S::Mass), oV = layout.offset(S::Volume);
  const int oJ = layout.offset(S::Momentum), oF = layout.offset(S::MomentumFlux);
  const int oGM = layout.offset(S::MassGradient), oGJ = layout.offset(S::MomentumGradient);
  const int oD = layout.offset(S::DiameterMoments), oSV = layout.offset(S::SpeciesVolume);
  const bool gradient = oGM >= 0 || oGJ >= 0;
  int axisOf[3] = {0, 0, 0};
  for (int k = 0; k < grid.dims(); ++k) axisOf[k] = grid.axes()[static_cast<std::size_t>(k)].axis;

  for (std::size_t i = 0; i < snap.size(); ++i) {
    if (!in[i]) continue;
    const double m = snap.mass[i] * weight, r = snap.radius[i];
    const double volume = 4.0 / 3.0 * std::numbers::pi * r * r * r * weight;
    const Vec3& v = snap.velocity[i];
    grid.forEachNear(snap.position[i], reach, [&](long point, const double* d) {
      double r2 = 0;
      for (int k = 0; k < grid.dims(); ++k) r2 += d[k] * d[k];
      const double phi = kernel.value(r2);
      double* s = sums.data() + point * stride;
      if (phi != 0) {
        if (oN >= 0) s[oN] += weight * phi;
        if (oM >= 0) s[oM] += m * phi;
        if (oV >= 0) s[oV] += volume * phi;
        if (oJ >= 0)
          for (int a = 0; a < 3; ++a) s[oJ + a] += m * v[a] * phi;
        if (oF >= 0)
          for (int a = 0; a < 3; ++a)
            for (int b = 0; b < 3; ++b) s[oF + 3 * a + b] += m * v[a] * v[b] * phi;
        if (oD >= 0) {
          const double dia = 2 * r;
          s[oD] += weight * phi * dia, s[oD + 1] += weight * phi * dia * dia;
          s[oD + 2] += weight * phi * dia * dia * dia, s[oD + 3] += weight * phi * dia * dia * dia * dia;
        }
        if (oSV >= 0) s[oSV + snap.species[i]] += volume * phi;
      }
      if (gradient) {
        const double g = kernel.gradientOverR(r2);
        if (g == 0) return;
        for (int k = 0; k < grid.dims(); ++k) {
          const int b = axisOf[k];
          const double dphi = g * d[k];  // d/dx_b of phi(x - x_i) at the point x
          if (oGM >= 0) s[oGM + b] += m * dphi;
          if (oGJ >= 0)
            for (int a = 0; a < 3; ++a) s[oGJ + 3 * a + b] += m * v[a] * dphi;
        }
      }
    });
  }

  if (!layout.needsContacts()) return;
  const int oC = layout.offset(S::ContactStress), oB = layout.offset(S::BoundaryForce), oFab = layout.offset(S::Fabric);
  for (const CgContact& c : snap.contacts) {
    const bool in1 = c.first >= 0 && in[static_cast<std::size_t>(c.first)];
    const bool in2 = c.second >= 0 && in[static_cast<std::size_t>(c.second)];
    if (!in1 && !in2) continue;
    // The branch within the group: centre to centre, or from the one centre in the group to the contact point.
    const Vec3 start = in1 ? c.firstCentre : c.secondCentre;
    const Vec3 end = in1 && in2 ? c.secondCentre : c.point;
    const Vec3 force = (in1 ? c.force : Vec3(-c.force)) * weight;  // on the body at `start`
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
    if (oB >= 0 && !(in1 && in2))
      grid.forEachNear(c.point, reach, [&](long point, const double* d) {
        double r2 = 0;
        for (int k = 0; k < grid.dims(); ++k) r2 += d[k] * d[k];
        const double phi = kernel.value(r2);
        double* s = sums.data() + point * stride + oB;
        for (int a = 0; a < 3; ++a) s[a] += force[a] * phi;
      });
    if (oFab >= 0)
      for (const long end2 : {in1 ? c.first : -1L, in2 ? c.second : -1L}) {
        if (end2 < 0) continue;
        const auto i = static_cast<std::size_t>(end2);
        const double ri = snap.radius[i], volume = 4.0 / 3.0 * std::numbers::pi * ri * ri * ri * weight;
        grid.forEachNear(snap.position[i], reach, [&](long point, const double* d) {
          double r2 = 0;
          for (int k = 0; k < grid.dims(); ++k) r2 += d[k] * d[k];
          const double phi = kernel.value(r2);
          double* s = sums.data() + point * stride + oFab;
          for (int a = 0; a < 3; ++a)
            for (int e = 0; e < 3; ++e) s[3 * a + e] += volume * c.normal[a] * c.normal[e] * phi;
        });
      }
  }
}

namespace {

struct PointSums {
  const double* s;
  const CgLayout& layout;
  double at(CgSum sum, int k = 0) const { return s[layout.offset(sum) + k]; }
};

void kineticStress(const PointSums& p, double* out) {
  const double rho = p.at(S::Mass);
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b)
      out[3 * a + b] = p.at(S::MomentumFlux, 3 * a + b) -
                       (rho > 0 ? p.at(S::Momentum, a) * p.at(S::Momentum, b) / rho : 0.0);
}

void totalStress(const PointSums& p, double* out) {
  kineticStress(p, out);
  for (int k = 0; k < 9; ++k) out[k] += p.at(S::ContactStress, k);
}

// |tau| = sqrt(tau:tau / 2) of the deviator of the symmetric part, and p.
void stressInvariants(const double* sigma, double& pressure, double& deviatoric) {
  pressure = (sigma[0] + sigma[4] + sigma[8]) / 3;
  double sum = 0;
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) {
      const double t = 0.5 * (sigma[3 * a + b] + sigma[3 * b + a]) - (a == b ? pressure : 0.0);
      sum += t * t;
    }
  deviatoric = std::sqrt(0.5 * sum);
}

void velocityGradient(const PointSums& p, double* out) {
  const double rho = p.at(S::Mass);
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b)
      out[3 * a + b] = rho > 0 ? (p.at(S::MomentumGradient, 3 * a + b) -
                                  p.at(S::Momentum, a) / rho * p.at(S::MassGradient, b)) / rho
                               : 0.0;
}

}  // namespace

std::vector<double> deriveCgField(const CgFieldInfo& f, const std::vector<double>& sums, const CgLayout& layout,
                                  long points, int speciesCount) {
  const int n = f.components < 0 ? speciesCount : f.components;
  std::vector<double> out(static_cast<std::size_t>(points * n));
  for (long k = 0; k < points; ++k) {
    const PointSums p{sums.data() + k * layout.stride(), layout};
    double* o = out.data() + k * n;
    const std::string& name = f.name;
    double sigma[9], L[9];
    if (name == "number_density") o[0] = p.at(S::Number);
    else if (name == "volume_fraction") o[0] = p.at(S::Volume);
    else if (name == "density") o[0] = p.at(S::Mass);
    else if (name == "momentum") for (int a = 0; a < 3; ++a) o[a] = p.at(S::Momentum, a);
    else if (name == "velocity") {
      const double rho = p.at(S::Mass);
      for (int a = 0; a < 3; ++a) o[a] = rho > 0 ? p.at(S::Momentum, a) / rho : 0.0;
    } else if (name == "kinetic_stress") kineticStress(p, o);
    else if (name == "contact_stress") for (int a = 0; a < 9; ++a) o[a] = p.at(S::ContactStress, a);
    else if (name == "stress") totalStress(p, o);
    else if (name == "pressure" || name == "deviatoric_stress" || name == "stress_ratio") {
      totalStress(p, sigma);
      double pressure = 0, deviatoric = 0;
      stressInvariants(sigma, pressure, deviatoric);
      o[0] = name == "pressure" ? pressure : name == "deviatoric_stress" ? deviatoric
                                                                           : (pressure > 0 ? deviatoric / pressure : 0.0);
    } else if (name == "interaction_force") for (int a = 0; a < 3; ++a) o[a] = p.at(S::BoundaryForce, a);
    else if (name == "velocity_gradient") velocityGradient(p, o);
    else if (name == "strain_rate" || name == "shear_rate") {
      velocityGradient(p, L);
      double D[9];
      for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b) D[3 * a + b] = 0.5 * (L[3 * a + b] + L[3 * b + a]);
      if (name == "strain_rate") for (int a = 0; a < 9; ++a) o[a] = D[a];
      else {
        const double trace = (D[0] + D[4] + D[8]) / 3;
        double sum = 0;
        for (int a = 0; a < 3; ++a)
          for (int b = 0; b < 3; ++b) {
            const double t = D[3 * a + b] - (a == b ? trace : 0.0);
            sum += t * t;
          }
        o[0] = std::sqrt(2 * sum);
      }
    } else if (name == "granular_temperature") {
      kineticStress(p, sigma);
      const double rho = p.at(S::Mass);
      o[0] = rho > 0 ? (sigma[0] + sigma[4] + sigma[8]) / (3 * rho) : 0.0;
    } else if (name == "fabric") for (int a = 0; a < 9; ++a) o[a] = p.at(S::Fabric, a);
    else if (name == "diameter_moments") {
      const double number = p.at(S::Number);
      for (int a = 0; a < 4; ++a) o[a] = number > 0 ? p.at(S::DiameterMoments, a) / number : 0.0;
    } else if (name == "species_volume_fraction") for (int a = 0; a < n; ++a) o[a] = p.at(S::SpeciesVolume, a);
    else if (name == "species_fraction") {
      const double nu = p.at(S::Volume);
      for (int a = 0; a < n; ++a) o[a] = nu > 0 ? p.at(S::SpeciesVolume, a) / nu : 0.0;
    }
  }
  return out;
}

}  // namespace dpm
