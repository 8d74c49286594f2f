// The measurements of the contacts: the elastic energy they store and the stress they carry in a region.
// Both read what the force computation left: the energy audit's ledger (contact/contact_energy.hpp, turned on
// by a case that declares an elastic_energy) and the contact records (engine/contact_record.hpp, kept for
// every force computation when a case declares a stress).
#include <cmath>

#include "core/diagnostics.hpp"
#include "io/particle_index.hpp"
#include "params/common_specs.hpp"
#include "protocol/measurement.hpp"
#include "protocol/measurement_parts.hpp"
#include "regions/region_key.hpp"
#include "registry/factory.hpp"

namespace dpm {
namespace {

// The elastic energy of the contacts' springs at the last force computation: normal, tangential (sliding),
// rolling and torsion, the audit's own terms (the energy_balance columns stored_*). The adhesion's potential
// is not a spring's and is left out.
class ElasticEnergy final : public Measurement {
 public:
  double value(const Simulation& s) const override {
    const ContactEnergyLedger& c = s.contactEnergy();
    return c.normal + c.tangential + c.rolling + c.torsion;
  }
  std::string unit() const override { return "J"; }
};

// One component of the stress in a region, compressive positive (granular mechanics' sign):
//   sigma_ab = ( sum_particles m v'_a v'_b + sum_contacts l_a f_b ) / V,
// v' the velocity about the region's mass-weighted mean velocity, of the free particles whose centre is in
// the region; the contacts those whose contact point is, f the force on the first body and l the branch
// vector from the second body's centre to the first's (particle pairs) or from the contact point to the
// particle's centre (a wall, which has no centre: the same as the branch from the centre to the contact point
// with the force on the wall). Off-diagonal components are the symmetric part.
class Stress final : public Measurement {
 public:
  Stress(std::unique_ptr<const Region> region, int a, int b) : region_(std::move(region)), a_(a), b_(b) {}
  double value(const Simulation& s) const override {
    const auto& p = s.particles();
    double mass = 0;
    Vec3 momentum = Vec3::Zero();
    for (std::size_t i = 0; i < p.mobile(); ++i)
      if (region_->contains(p.position[i])) mass += p.mass(i), momentum += p.mass(i) * p.velocity[i];
    double sum = 0;
    if (mass > 0) {
      const Vec3 mean = momentum / mass;
      for (std::size_t i = 0; i < p.mobile(); ++i)
        if (region_->contains(p.position[i])) {
          const Vec3 v = p.velocity[i] - mean;
          sum += p.mass(i) * v[a_] * v[b_];
        }
    }
    const ParticleIndex index(p);
    for (const ContactRecord& c : s.contactRecords()) {
      if (!region_->contains(c.point)) continue;
      const auto first = index.find(c.first);
      if (!first) continue;
      Vec3 branch = p.position[*first] - c.point;
      if (c.wall < 0) {  // a periodic partner is recorded by id, not its image's position: the branch from the geometry
        const auto second = index.find(c.second);
        if (!second) continue;
        branch = -(p.radius[*first] + p.radius[*second] - c.overlap - c.startOffset) * c.normal;
      }
      const Vec3 force = c.normalForce + c.tangentialForce;
      sum += 0.5 * (branch[a_] * force[b_] + branch[b_] * force[a_]);
    }
    return sum / region_->volume().value;
  }
  std::string unit() const override { return "Pa"; }

 private:
  std::unique_ptr<const Region> region_;
  int a_, b_;
};

}  // namespace

void registerContactMeasurements(Catalog& catalog) {
  {
    Spec s("elastic_energy", "the elastic energy stored in the contacts' springs (normal, tangential, rolling, "
                             "torsion; not the adhesion's potential), J. Turns on the contacts' energy audit, which "
                             "runs the general contact kernel (slower than a compiled one)");
    declareName(s);
    Factory<Measurement>::add(catalog, "measurement", std::move(s), [](const Params&, BuildContext& c) {
      c.energyAudit = true;
      return std::make_unique<ElasticEnergy>();
    });
  }
  {
    Spec s("stress", "one component of the stress tensor in a region, compressive positive: (sum of m v'v' over the "
                     "free particles whose centre is in it, v' about their mean velocity, + sum of branch (x) force "
                     "over the contacts whose contact point is in it) / its volume, Pa");
    declareName(s);
    regionKey(s, "region", "where the stress is averaged; its volume must be exact (box, sphere, cylinder, "
                           "axis-aligned half-space)");
    s.choice("component", {"xx", "yy", "zz", "xy", "xz", "yz"}, "which component");
    Factory<Measurement>::add(catalog, "measurement", std::move(s), [](const Params& p, BuildContext& c) {
      auto region = makeRegion(p.section("region"), c);
      if (!region->volume().exact())
        throw CaseError(p.whereOf("region"), "a stress needs the exact volume of its region, and this '" +
                                                 p.section("region").type + "' region has only a Monte Carlo "
                                                 "estimate; use a box, sphere, cylinder or an axis-aligned half-space");
      c.recordContacts = true;
      const std::string component = p.string("component");
      return std::make_unique<Stress>(std::move(region), component[0] - 'x', component[1] - 'x');
    });
  }
}

}  // namespace dpm
