// Boundary 'delete_box': an outflow; particles whose centre enters the box are removed.
#include "boundaries/boundary.hpp"
#include "core/box.hpp"
#include "core/diagnostics.hpp"
#include "engine/build_context.hpp"
#include "params/common_specs.hpp"
#include "particles/particle_store.hpp"
#include "registry/factory.hpp"

namespace dpm {
namespace {

class DeleteBox final : public Boundary {
 public:
  explicit DeleteBox(const Box& box) : box_(box) {}
  bool actsDuringRun() const override { return true; }
  std::size_t duringRun(ParticleStore& particles, double) override {
    std::size_t removed = 0;
    for (std::size_t i = particles.owned(); i-- > 0;)
      if (box_.contains(particles.position[i])) {
        particles.removeOwned(i);
        ++removed;
      }
    return removed;
  }

 private:
  Box box_;
};

}  // namespace

void registerDeleteBox(Catalog& catalog) {
  Spec s("delete_box", "outflow: particles whose centre enters the box are removed");
  s.section("region", boxSpec(), "the box");
  Factory<Boundary>::add(catalog, "boundary", std::move(s), [](const Params& p, BuildContext&) {
    return std::make_unique<DeleteBox>(readBox(p, "region"));
  });
}

}  // namespace dpm
