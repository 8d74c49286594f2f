// The measurement types (kind 'measurement') of the particles' state. Each is over the free particles (held
// ones are scenery), of the species listed (all when none are), and, where it takes one, inside a region.
// Those of the contacts are in contact_measurements.cpp, those of a flow's front and flux in flow_measurements.cpp.
#include <algorithm>
#include <limits>

#include "core/box.hpp"
#include "core/diagnostics.hpp"
#include "engine/build_context.hpp"
#include "engine/simulation.hpp"
#include "regions/region.hpp"
#include "regions/region_key.hpp"
#include "protocol/measurement.hpp"
#include "protocol/measurement_parts.hpp"
#include "params/common_specs.hpp"
#include "registry/factory.hpp"

namespace dpm {
namespace {

class KineticEnergy final : public Measurement {
 public:
  KineticEnergy(const Params& p, BuildContext& c) : selection_(p, c) {}
  double value(const Simulation& s) const override {
    const auto& p = s.particles();
    double e = 0;
    selection_.forEach(s, [&](std::size_t i) {
      e += 0.5 * p.mass(i) * p.velocity[i].squaredNorm() + 0.5 * p.angularVelocity[i].squaredNorm() / p.invInertia[i];
    });
    return e;
  }
  std::string unit() const override { return "J"; }

 private:
  Selection selection_;
};

class Count final : public Measurement {
 public:
  Count(const Params& p, BuildContext& c, bool mass) : selection_(p, c), mass_(mass) {}
  double value(const Simulation& s) const override {
    double total = 0;
    selection_.forEach(s, [&](std::size_t i) { total += mass_ ? s.particles().mass(i) : 1.0; });
    return total;
  }
  std::string unit() const override { return mass_ ? "kg" : "1"; }

 private:
  Selection selection_;
  bool mass_;
};

// The centre of the selected particles' mass, or of their volume (`weight: volume`, which differs from the
// mass's where species' densities differ); with `velocity`, the velocity of that centre.
class CentreOfMass final : public Measurement {
 public:
  CentreOfMass(const Params& p, BuildContext& c, bool velocity)
      : selection_(p, c), axis_(axisOf(p)), byVolume_(p.has("weight") && p.string("weight") == "volume"),
        velocity_(velocity) {}
  double value(const Simulation& s) const override {
    const auto& p = s.particles();
    double moment = 0, weight = 0;
    selection_.forEach(s, [&](std::size_t i) {
      const double w = byVolume_ ? p.radius[i] * p.radius[i] * p.radius[i] : p.mass(i);  // 4 pi / 3 cancels
      moment += w * (velocity_ ? p.velocity[i] : p.position[i])[axis_];
      weight += w;
    });
    return weight > 0 ? moment / weight : std::numeric_limits<double>::quiet_NaN();
  }
  std::string unit() const override { return velocity_ ? "m/s" : "m"; }

 private:
  Selection selection_;
  int axis_;
  bool byVolume_, velocity_;
};

// The front of a flow: the largest coordinate along an axis of any selected particle's centre.
class LargestPosition final : public Measurement {
 public:
  LargestPosition(const Params& p, BuildContext& c) : selection_(p, c), axis_(axisOf(p)) {}
  double value(const Simulation& s) const override {
    double largest = -std::numeric_limits<double>::infinity();
    selection_.forEach(s, [&](std::size_t i) { largest = std::max(largest, s.particles().position[i][axis_]); });
    return largest;
  }
  std::string unit() const override { return "m"; }

 private:
  Selection selection_;
  int axis_;
};

// The force (or the torque about the wall's reference point) the particles exerted on a wall in the last step
// (walls/wall.hpp), one component.
class WallLoad final : public Measurement {
 public:
  WallLoad(const Params& p, std::size_t wall, bool torque) : wall_(wall), axis_(axisOf(p)), torque_(torque) {}
  double value(const Simulation& s) const override {
    const Wall& w = *s.walls().at(wall_);
    return (torque_ ? w.torque : w.force)[axis_];
  }
  std::string unit() const override { return torque_ ? "N m" : "N"; }

 private:
  std::size_t wall_;
  int axis_;
  bool torque_;
};

}  // namespace

void declareSelection(Spec& s) {
  s.references("species", "species", "only particles of these species (default: every free particle)").optional();
  regionKey(s, "region", "only particles whose centre is in this region (default: all)").optional();
}

void declareName(Spec& s) {
  s.string("name", "the name conditions and the series use (letters, digits and '_', starting with a letter)");
}

void declareComponent(Spec& s) { s.choice("component", {"x", "y", "z"}, "which component"); }

void registerMeasurements(Catalog& catalog) {
  catalog.kind("measurement", "a named quantity of the run, for event conditions and the measurement_series output");
  {
    Spec s("kinetic_energy", "kinetic energy (translational + rotational) of the free particles selected, J");
    declareName(s);
    declareSelection(s);
    Factory<Measurement>::add(catalog, "measurement", std::move(s), [](const Params& p, BuildContext& c) {
      return std::make_unique<KineticEnergy>(p, c);
    });
  }
  {
    Spec s("count", "how many free particles are selected (in a box: a fill level, what is left in a silo)");
    declareName(s);
    declareSelection(s);
    Factory<Measurement>::add(catalog, "measurement", std::move(s), [](const Params& p, BuildContext& c) {
      return std::make_unique<Count>(p, c, false);
    });
  }
  {
    Spec s("mass", "the mass of the free particles selected, kg");
    declareName(s);
    declareSelection(s);
    Factory<Measurement>::add(catalog, "measurement", std::move(s), [](const Params& p, BuildContext& c) {
      return std::make_unique<Count>(p, c, true);
    });
  }
  {
    Spec s("centre_of_mass", "one coordinate of the centre of mass (or of volume) of the free particles selected, m "
                             "(NaN if none)");
    declareName(s);
    declareSelection(s);
    declareComponent(s);
    s.choice("weight", {"mass", "volume"}, "the centre of the particles' mass, or of their volume (which differs "
                                           "when the species' densities differ)")
        .byDefault("mass");
    Factory<Measurement>::add(catalog, "measurement", std::move(s), [](const Params& p, BuildContext& c) {
      return std::make_unique<CentreOfMass>(p, c, false);
    });
  }
  {
    Spec s("mean_velocity", "one component of the velocity of the centre of mass of the free particles selected "
                            "(their mass-weighted mean velocity), m/s (NaN if none)");
    declareName(s);
    declareSelection(s);
    declareComponent(s);
    Factory<Measurement>::add(catalog, "measurement", std::move(s), [](const Params& p, BuildContext& c) {
      return std::make_unique<CentreOfMass>(p, c, true);
    });
  }
  {
    Spec s("largest_position", "the largest coordinate of any selected particle's centre (the front of a flow), m");
    declareName(s);
    declareSelection(s);
    declareComponent(s);
    Factory<Measurement>::add(catalog, "measurement", std::move(s), [](const Params& p, BuildContext& c) {
      return std::make_unique<LargestPosition>(p, c);
    });
  }
  for (const bool torque : {false, true}) {
    Spec s(torque ? "wall_torque" : "wall_force",
           torque ? "one component of the torque the particles exerted on a wall in the last step, about its reference "
                    "point (a drum's driving torque), N m"
                  : "one component of the force the particles exerted on a wall in the last step, N");
    declareName(s);
    declareWallIndex(s);
    declareComponent(s);
    Factory<Measurement>::add(catalog, "measurement", std::move(s), [torque](const Params& p, BuildContext& c) {
      return std::make_unique<WallLoad>(p, c.wallIndex(p), torque);
    });
  }
  registerContactMeasurements(catalog);
  registerFlowMeasurements(catalog);
}

}  // namespace dpm
