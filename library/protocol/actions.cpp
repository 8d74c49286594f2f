// The actions an event can take (kind 'action').
#include <fmt/core.h>

#include "core/box.hpp"
#include "core/diagnostics.hpp"
#include "core/text.hpp"
#include "engine/build_context.hpp"
#include "engine/simulation.hpp"
#include "params/common_specs.hpp"
#include "regions/region.hpp"
#include "regions/region_key.hpp"
#include "protocol/protocol.hpp"
#include "registry/factory.hpp"

namespace dpm {
namespace {

class WallSwitch final : public Action {
 public:
  WallSwitch(std::size_t wall, bool on) : wall_(wall), on_(on) {}
  std::size_t apply(Simulation& s) const override {
    s.setWallEnabled(wall_, on_);
    return 0;
  }
  std::string describe() const override { return std::string(on_ ? "enable" : "disable") + " walls[" + std::to_string(wall_) + "]"; }

 private:
  std::size_t wall_;
  bool on_;
};

class RemoveParticles final : public Action {
 public:
  explicit RemoveParticles(std::unique_ptr<Region> region) : region_(std::move(region)) {}
  std::size_t apply(Simulation& s) const override {
    const std::size_t n = s.removeFreeParticles([this](const Vec3& x) { return region_->contains(x); });
    fmt::print("  removed {} particles\n", n);
    return n;
  }
  std::string describe() const override {
    const Box b = region_->bounds();
    return "remove the free particles in the region within " + formatVector(b.min) + " to " + formatVector(b.max) + " m";
  }

 private:
  std::unique_ptr<Region> region_;
};

class SetGravity final : public Action {
 public:
  explicit SetGravity(const Vec3& g) : g_(g) {}
  std::size_t apply(Simulation& s) const override {
    s.setGravity(g_);
    return 0;
  }
  std::string describe() const override { return "gravity " + formatVector(g_) + " m/s^2"; }

 private:
  Vec3 g_;
};

}  // namespace

void registerActions(Catalog& catalog) {
  catalog.kind("action", "what an event does to the run");
  for (const bool on : {false, true}) {
    Spec s(on ? "enable_wall" : "disable_wall",
           on ? "the wall acts on particles again (and is drawn)" : "the wall stops acting on particles (a gate opens); "
                                                                    "it goes on moving, and is no longer drawn");
    declareWallIndex(s);
    Factory<Action>::add(catalog, "action", std::move(s), [on](const Params& p, BuildContext& c) {
      return std::make_unique<WallSwitch>(c.wallIndex(p), on);
    });
  }
  {
    Spec s("remove_particles", "removes the free particles whose centre is in a region (cut a fill level: a "
                               "half_space), booking their energy as removed");
    regionKey(s, "region", "where particles are removed");
    Factory<Action>::add(catalog, "action", std::move(s), [](const Params& p, BuildContext& c) {
      return std::make_unique<RemoveParticles>(makeRegion(p.section("region"), c));
    });
  }
  {
    Spec s("set_gravity", "switches gravity (tilt a chute once it is filled); the change of potential energy is booked "
                          "in the energy balance");
    s.vector("gravity", Dimension::Acceleration(), "the new gravitational acceleration");
    Factory<Action>::add(catalog, "action", std::move(s), [](const Params& p, BuildContext&) {
      return std::make_unique<SetGravity>(p.vector("gravity"));
    });
  }
}

}  // namespace dpm
