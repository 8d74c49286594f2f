// Boundary 'delete_box': an outflow; particles whose centre enters the region (a box, or any region kind) are
// removed. The engine books their energy as removed.
#include "boundaries/boundary.hpp"
#include "core/box.hpp"
#include "core/diagnostics.hpp"
#include "engine/build_context.hpp"
#include "particles/particle_store.hpp"
#include "regions/region.hpp"
#include "regions/region_key.hpp"
#include "registry/factory.hpp"

namespace dpm {
namespace {

// Removes, once a step, the owned particles for which `inside` holds (from the back: removal moves the last
// particle into the freed slot).
template <class Inside>
std::size_t removeInside(ParticleStore& particles, const Inside& inside) {
  std::size_t removed = 0;
  for (std::size_t i = particles.owned(); i-- > 0;)
    if (inside(particles.position[i])) {
      particles.removeOwned(i);
      ++removed;
    }
  return removed;
}

// A box keeps its inline test: the outflow of most scenes costs what it did before regions.
class DeleteBox final : public Boundary {
 public:
  explicit DeleteBox(const Box& box) : box_(box) {}
  bool actsDuringRun() const override { return true; }
  std::size_t duringRun(ParticleStore& particles, double) override {
    return removeInside(particles, [&](const Vec3& x) { return box_.contains(x); });
  }

 private:
  Box box_;
};

class DeleteRegion final : public Boundary {
 public:
  explicit DeleteRegion(std::unique_ptr<Region> region) : region_(std::move(region)) {}
  bool actsDuringRun() const override { return true; }
  std::size_t duringRun(ParticleStore& particles, double) override {
    return removeInside(particles, [&](const Vec3& x) { return region_->contains(x); });
  }

 private:
  std::unique_ptr<Region> region_;
};

}  // namespace

void registerDeleteBox(Catalog& catalog) {
  Spec s("delete_box", "outflow: particles whose centre enters the region are removed");
  regionKey(s, "region", "where particles are removed: a box, or any region");
  Factory<Boundary>::add(catalog, "boundary", std::move(s), [](const Params& p, BuildContext& context) -> std::unique_ptr<Boundary> {
    auto region = makeRegion(p.section("region"), context);
    if (const auto box = region->asBox()) return std::make_unique<DeleteBox>(*box);
    return std::make_unique<DeleteRegion>(std::move(region));
  });
}

}  // namespace dpm
