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
  PeriodicBoundary(int axis, SourceLocation where) : axis_(axis), where_(std::move(where)) {}
  void configure(Topology& topology) const override {
    bool& periodic = topology.periodic[static_cast<std::size_t>(axis_)];
    if (periodic)
      throw CaseError(where_, std::string("axis ") + char('x' + axis_) + " is already periodic (given twice)");
    periodic = true;
  }

 private:
  int axis_;
  SourceLocation where_;
};

}  // namespace

void registerDeleteBox(Catalog& catalog);

void registerBoundaries(Catalog& catalog) {
  catalog.kind("boundary", "a condition at the edges of the simulation domain");
  registerDeleteBox(catalog);
  Spec s("periodic", "periodic in one axis, between the domain's faces in that axis");
  s.choice("axis", {"x", "y", "z"}, "the periodic axis");
  Factory<Boundary>::add(catalog, "boundary", std::move(s), [](const Params& p, BuildContext&) {
    return std::make_unique<PeriodicBoundary>(p.string("axis")[0] - 'x', p.whereOf("axis"));
  });
}

}  // namespace dpm
