// The sums of a cylindrical coarse-graining stage (cg_cylinder.hpp): the Cartesian kernel at each grid point or
// ring sample, vectors and tensors in the frame's components (theta resolved: rotated when the frame closes) or
// in each sample's own basis (theta averaged); over the annulus, the kernel in z with each particle's basis.
#include <cmath>

#include "cg/cg_cylinder.hpp"
#include "cg/cg_fields.hpp"
#include "cg/cg_terms.hpp"

namespace dpm {
namespace {

// A tensor's frame components, R T R^T with R's rows e1, e2, axis, from its Cartesian ones.
void frameTensor(const CgCylinderFrame& f, const double* t, double* out) {
  const Vec3 rows[3] = {f.e1, f.e2, f.axis};
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) {
      double sum = 0;
      for (int c = 0; c < 3; ++c)
        for (int d = 0; d < 3; ++d) sum += rows[a][c] * t[3 * c + d] * rows[b][d];
      out[3 * a + b] = sum;
    }
}

// The terms of a particle (or a contact's vectors) in the basis at (c, s), from the frame's components.
CgParticleTerms inBasis(const CgParticleTerms& frame, double c, double s, double* fabric) {
  CgParticleTerms t = frame;
  cgToLocal(c, s, frame.velocity, t.velocity);
  if (frame.fabric) {
    for (int a = 0; a < 9; ++a) fabric[a] = frame.fabric[a];
    cgTensorToLocal(c, s, fabric);
    t.fabric = fabric;
  }
  return t;
}

void addTensor(double* s, const double* l, const double* f, double w) {
  for (int a = 0; a < 3; ++a)
    for (int e = 0; e < 3; ++e) s[3 * a + e] += l[a] * f[e] * w;
}

// The unit direction of a frame position's theta: (cos, sin), (1, 0) on the axis.
void azimuth(const Vec3& xf, double& c, double& s) {
  const double r = std::hypot(xf[0], xf[1]);
  c = r > 0 ? xf[0] / r : 1.0, s = r > 0 ? xf[1] / r : 0.0;
}

struct Context {
  const CgSnapshot& snap;
  const CgCylinder& cyl;
  const CgGrid& grid;
  const CgKernel& kernel;
  const CgOffsets o;
  const int stride;
  std::vector<double>& sums;
  double* at(long flat) const { return sums.data() + flat * stride; }
};

// Theta resolved or averaged over ring samples: the Cartesian kernel at each point or sample near the particle.
void addParticleOnRings(const Context& x, const Vec3& xf, const CgParticleTerms& terms) {
  const bool local = !x.cyl.resolvesTheta(), gradient = x.o.gradient();
  const int components = x.cyl.resolvesZ() ? 3 : 2;  // z averaged: the kernel in the plane
  double fabric[9];
  for (const CgRingHit& h : x.cyl.near(xf, x.kernel.cutoff())) {
    const double phi = x.kernel.value(h.r2), g = gradient ? x.kernel.gradientOverR(h.r2) : 0.0;
    if (phi == 0 && g == 0) continue;
    double* s = x.at(h.flat);
    const CgParticleTerms t = local ? inBasis(terms, h.cosine, h.sine, fabric) : terms;
    if (phi != 0) addCgValue(s, x.o, t, phi);
    if (g == 0) continue;
    double grad[3] = {g * h.d[0], g * h.d[1], g * h.d[2]};  // of phi(x - x_i) at the point, frame components
    if (local) cgToLocal(h.cosine, h.sine, grad, grad);
    for (int b = 0; b < components; ++b) addCgGradient(s, x.o, t, b, grad[b]);
  }
}

// Over the annulus: the kernel in z (or 1), the particle's own basis.
void addParticleOnAnnulus(const Context& x, const Vec3& xf, const CgParticleTerms& frame) {
  double c, s, fabric[9];
  azimuth(xf, c, s);
  const CgParticleTerms t = inBasis(frame, c, s, fabric);
  const bool gradient = x.o.gradient();
  x.grid.forEachNear(xf, x.kernel.cutoff(), [&](long flat, const double* d, double r2) {
    const double phi = x.kernel.value(r2);
    double* sum = x.at(flat);
    if (phi != 0) addCgValue(sum, x.o, t, phi);
    if (!gradient || x.grid.dims() == 0) return;
    const double g = x.kernel.gradientOverR(r2);
    if (g != 0) addCgGradient(sum, x.o, t, 2, g * d[0]);
  });
}

// A contact's branch from `start` to `end` (frame coordinates) carrying l (x) f, and, for a body outside the group,
// its force at the contact point.
void addContact(const Context& x, const Vec3& start, const Vec3& end, const Vec3& point, const Vec3& branch,
                const Vec3& force, int oC, int oB) {
  const double reach = x.kernel.cutoff();
  double l[3] = {branch[0], branch[1], branch[2]}, f[3] = {force[0], force[1], force[2]};
  if (!x.cyl.resolvesR()) {  // the annulus: in the contact point's basis, along z
    double c, s;
    azimuth(point, c, s);
    cgToLocal(c, s, l, l), cgToLocal(c, s, f, f);
    if (oC >= 0) {
      const double b[1] = {end[2] - start[2]};
      x.grid.forEachNearSegment(start, end, reach, [&](long flat, const double* p) {
        const double w = x.kernel.lineIntegral(p, b);
        if (w != 0) addTensor(x.at(flat) + oC, l, f, w);
      });
    }
    if (oB >= 0)
      x.grid.forEachNear(point, reach, [&](long flat, const double*, double r2) {
        const double phi = x.kernel.value(r2);
        for (int a = 0; a < 3; ++a) x.at(flat)[oB + a] += f[a] * phi;
      });
    return;
  }
  const bool local = !x.cyl.resolvesTheta();
  double ll[3], fl[3];
  if (oC >= 0) {
    const Vec3 middle = 0.5 * (start + end), b = end - start;
    const double half = 0.5 * (x.cyl.resolvesZ() ? b.norm() : std::hypot(b[0], b[1]));
    for (const CgRingHit& h : x.cyl.near(middle, reach + half)) {
      // p = start - point, the point being middle + d (from the middle's image along a periodic axis)
      const double p[3] = {start[0] - middle[0] - h.d[0], start[1] - middle[1] - h.d[1], start[2] - middle[2] - h.d[2]};
      const double w = x.kernel.lineIntegral(p, b.data());
      if (w == 0) continue;
      if (!local) {
        addTensor(x.at(h.flat) + oC, l, f, w);
        continue;
      }
      cgToLocal(h.cosine, h.sine, l, ll), cgToLocal(h.cosine, h.sine, f, fl);
      addTensor(x.at(h.flat) + oC, ll, fl, w);
    }
  }
  if (oB >= 0)
    for (const CgRingHit& h : x.cyl.near(point, reach)) {
      const double phi = x.kernel.value(h.r2);
      if (phi == 0) continue;
      if (local) cgToLocal(h.cosine, h.sine, f, fl);
      for (int a = 0; a < 3; ++a) x.at(h.flat)[oB + a] += (local ? fl : f)[a] * phi;
    }
}

}  // namespace

void accumulateCgCylindrical(const CgSnapshot& snap, const CgGroup& group, const CgCylinder& cyl, const CgGrid& grid,
                             const CgKernel& kernel, const CgLayout& layout, std::vector<double>& sums) {
  const CgCylinderFrame& frame = cyl.frame();
  const std::size_t n = snap.size();
  std::vector<Vec3> xf(n);
  std::vector<char> in(n);
  for (std::size_t i = 0; i < n; ++i) {
    in[i] = !snap.held[i] && group.hasSpecies[static_cast<std::size_t>(snap.species[i])];
    if (!in[i]) continue;
    xf[i] = frame.toFrame(snap.position[i]);
    in[i] = cyl.inRange(cyl.cylindrical(xf[i]));
  }
  const Context x{snap, cyl, grid, kernel, CgOffsets(layout), layout.stride(), sums};
  const std::vector<double> directions = x.o.fabric >= 0 ? cgContactDirections(snap, in) : std::vector<double>{};
  for (std::size_t i = 0; i < n; ++i) {
    if (!in[i]) continue;
    const double dia = 2 * snap.radius[i];
    const Vec3 v = frame.components(snap.velocity[i]);
    double fabric[9];
    if (x.o.fabric >= 0) frameTensor(frame, directions.data() + 9 * i, fabric);
    const CgParticleTerms terms{snap.mass[i], cgSphereVolume(snap.radius[i]),
                                {dia, dia * dia, dia * dia * dia, dia * dia * dia * dia}, snap.species[i],
                                {v[0], v[1], v[2]}, x.o.fabric >= 0 ? fabric : nullptr};
    if (cyl.resolvesR())
      addParticleOnRings(x, xf[i], terms);
    else
      addParticleOnAnnulus(x, xf[i], terms);
  }

  const int oC = layout.offset(CgSum::ContactStress), oB = layout.offset(CgSum::BoundaryForce);
  if (oC < 0 && oB < 0) return;
  CgBranch b;
  for (const CgContact& c : snap.contacts) {
    if (!cgBranchOf(c, in, b)) continue;
    addContact(x, frame.toFrame(b.start), frame.toFrame(b.end), frame.toFrame(c.point), frame.components(b.start - b.end),
               frame.components(b.force), oC, b.pair ? -1 : oB);
  }
}

}  // namespace dpm
