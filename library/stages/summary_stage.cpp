// Stage 'final_state': a JSON record of the state at the end of the run (counts, energy, extent),
// for scripts that check a run without reading VTK.
#include <nlohmann/json.hpp>

#include "core/diagnostics.hpp"
#include "engine/simulation.hpp"
#include "io/atomic_file.hpp"
#include "params/common_specs.hpp"
#include "registry/factory.hpp"
#include "stages/stage.hpp"

namespace dpm {
namespace {

class FinalStateStage final : public Stage {
 public:
  explicit FinalStateStage(std::string file) : file_(std::move(file)) {}
  std::vector<std::string> fileNames() const override { return {file_}; }
  std::vector<std::filesystem::path> run(const Simulation& s, const std::filesystem::path& folder) override {
    const auto& p = s.particles();
    Vec3 lo = Vec3::Constant(0), hi = Vec3::Constant(0), centre = Vec3::Zero();
    double mass = 0;
    for (std::size_t i = 0; i < p.mobile(); ++i) {  // the free particles (held ones have no finite mass)
      lo = i ? lo.cwiseMin(p.position[i]) : p.position[i];
      hi = i ? hi.cwiseMax(p.position[i]) : p.position[i];
      centre += p.mass(i) * p.position[i];
      mass += p.mass(i);
    }
    if (mass > 0) centre /= mass;
    auto vec = [](const Vec3& v) { return nlohmann::json::array({v.x(), v.y(), v.z()}); };
    const nlohmann::json j = {{"time", s.time()},
                              {"steps", s.steps()},
                              {"particles", p.owned()},
                              {"held_particles", p.owned() - p.mobile()},
                              {"contacts", s.contactCount()},
                              {"inserted_during_run", s.inserted()},
                              {"removed_during_run", s.removed()},
                              {"kinetic_energy", s.kineticEnergy()},
                              {"translational_energy", s.translationalEnergy()},
                              {"rotational_energy", s.rotationalEnergy()},
                              {"mass", mass},
                              {"centre_of_mass", vec(centre)},
                              {"bounding_box", {{"min", vec(lo)}, {"max", vec(hi)}}}};
    const auto target = folder / file_;
    writeFileAtomically(target, j.dump(2) + "\n");
    return {target};
  }

 private:
  std::string file_;
};

}  // namespace

void registerStages(Catalog& catalog) {
  catalog.kind("stage", "an analysis step run after the simulation");
  Spec s("final_state", "writes the final state's counts, kinetic energy, centre of mass and extent as JSON");
  s.string("file", "file name inside the run folder").byDefault("final_state.json");
  Factory<Stage>::add(catalog, "stage", std::move(s), [](const Params& p, BuildContext&) {
    requirePlainFileName(p, "file");
    return std::make_unique<FinalStateStage>(p.string("file"));
  });
}

}  // namespace dpm
