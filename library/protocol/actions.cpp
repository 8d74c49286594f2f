// The actions an event can take (kind 'action').
#include <fmt/core.h>

#include "core/box.hpp"
#include "core/diagnostics.hpp"
#include "core/text.hpp"
#include "engine/build_context.hpp"
#include "engine/simulation.hpp"
#include "expr/parameters.hpp"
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

// A boundary, an inserter or an output switched off or on (Simulation::set*Enabled says what each means).
class Switch final : public Action {
 public:
  using Setter = void (Simulation::*)(std::size_t, bool);
  Switch(Setter set, std::size_t index, bool on, std::string what)
      : set_(set), index_(index), on_(on), what_(std::move(what)) {}
  std::size_t apply(Simulation& s) const override {
    (s.*set_)(index_, on_);
    return 0;
  }
  std::string describe() const override { return std::string(on_ ? "enable " : "disable ") + what_; }

 private:
  Setter set_;
  std::size_t index_;
  bool on_;
  std::string what_;
};

class StartWallMotion final : public Action {
 public:
  explicit StartWallMotion(std::size_t wall) : wall_(wall) {}
  std::size_t apply(Simulation& s) const override {
    s.startWallMotion(wall_);
    return 0;
  }
  std::string describe() const override { return "start the motion of walls[" + std::to_string(wall_) + "]"; }

 private:
  std::size_t wall_;
};

class SetParameter final : public Action {
 public:
  SetParameter(std::size_t index, std::string name, double value) : index_(index), name_(std::move(name)), value_(value) {}
  std::size_t apply(Simulation& s) const override {
    s.setParameter(index_, value_);
    return 0;
  }
  std::string describe() const override { return "parameter " + name_ + " = " + formatNumber(value_); }

 private:
  std::size_t index_;
  std::string name_;
  double value_;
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
  for (const bool on : {false, true}) {
    Spec s(on ? "enable_boundary" : "disable_boundary",
           on ? "a run-time boundary (delete_box) acts again" : "a run-time boundary (delete_box) stops acting: an "
                                                                "outflow closes; a periodic boundary cannot be switched");
    s.integer("boundary", "the boundary's index in 'boundaries' (from 0)").in(Range::nonNegative());
    Factory<Action>::add(catalog, "action", std::move(s), [on](const Params& p, BuildContext& c) {
      return std::make_unique<Switch>(&Simulation::setBoundaryEnabled, c.runBoundaryIndex(p), on,
                                      "boundaries[" + std::to_string(p.integer("boundary")) + "]");
    });
  }
  for (const bool on : {false, true}) {
    Spec s(on ? "enable_inserter" : "disable_inserter",
           on ? "a rate insertion inserts again, at its rate from now on" : "a rate insertion stops inserting; nothing "
                                                                             "is owed for the time it is off");
    s.integer("insertion", "the insertion's index in 'particles' (from 0); it must insert during the run (rate_box)")
        .in(Range::nonNegative());
    Factory<Action>::add(catalog, "action", std::move(s), [on](const Params& p, BuildContext& c) {
      return std::make_unique<Switch>(&Simulation::setInserterEnabled, c.runInserterIndex(p), on,
                                      "particles[" + std::to_string(p.integer("insertion")) + "]");
    });
  }
  for (const bool on : {false, true}) {
    Spec s(on ? "enable_output" : "disable_output",
           on ? "an output writes again, from its next scheduled time (its schedule ran on while it was off)"
              : "an output stops writing (also the final state at the end of the run) until it is enabled again");
    s.integer("output", "the output's index in 'outputs' (from 0)").in(Range::nonNegative());
    Factory<Action>::add(catalog, "action", std::move(s), [on](const Params& p, BuildContext& c) {
      return std::make_unique<Switch>(&Simulation::setOutputEnabled, c.outputIndex(p), on,
                                      "outputs[" + std::to_string(p.integer("output")) + "]");
    });
  }
  {
    Spec s("start_wall_motion", "a wall declared 'motion_starts: by_event' starts its motion: its velocity and "
                                "angular velocity expressions are evaluated at t - t_start from now on");
    declareWallIndex(s);
    Factory<Action>::add(catalog, "action", std::move(s), [](const Params& p, BuildContext& c) {
      const std::size_t wall = c.wallIndex(p);
      if (c.walls && !(*c.walls)[wall]->startsByEvent())
        throw CaseError(p.whereOf("wall"), "walls[" + std::to_string(wall) + "] moves from the start: give it "
                                           "'motion_starts: by_event' for start_wall_motion to start it");
      return std::make_unique<StartWallMotion>(wall);
    });
  }
  {
    Spec s("set_parameter", "changes a named parameter (in 'parameters'): every expression that uses it follows "
                            "from the next step (a wall's velocity at once)");
    s.string("name", "the parameter's name");
    s.real("value", Dimension::none(), "its new value");
    Factory<Action>::add(catalog, "action", std::move(s), [](const Params& p, BuildContext& c) {
      const std::string name = p.string("name");
      const auto k = c.parameters->index(name);
      if (!k) {
        const std::string guess = closestMatch(name, c.parameters->names());
        std::string known;
        for (const auto& n : c.parameters->names()) known += (known.empty() ? "" : ", ") + n;
        throw CaseError(p.whereOf("name"), "no parameter is named '" + name + "'" +
                                               (!guess.empty()   ? "; did you mean '" + guess + "'?"
                                                : known.empty() ? " (the case declares none in 'parameters')"
                                                                : " (declared: " + known + ")"));
      }
      return std::make_unique<SetParameter>(*k, name, p.real("value"));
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
