// Boundary 'periodic': particles leaving the domain through one face re-enter through the opposite
// face, and interact across it.
#include "boundaries/boundary.hpp"
#include "core/diagnostics.hpp"
#include "engine/build_context.hpp"
#include "registry/factory.hpp"

namespace dpm {
namespace {

class PeriodicBoundary final : public Boundary {
 public:
  explicit PeriodicBoundary(int axis) : axis_(axis) {}
  void configure(Topology& topology) const override { topology.periodic[static_cast<std::size_t>(axis_)] = true; }

 private:
  int axis_;
};

}  // namespace

void registerBoundaries(Catalog& catalog) {
  catalog.kind("boundary", "a condition at the edges of the simulation domain");
  Spec s("periodic", "periodic in one axis, between the domain's faces in that axis");
  s.choice("axis", {"x", "y", "z"}, "the periodic axis");
  Factory<Boundary>::add(catalog, "boundary", std::move(s), [](const Params& p, BuildContext&) {
    return std::make_unique<PeriodicBoundary>(p.string("axis")[0] - 'x');
  });
}

}  // namespace dpm
