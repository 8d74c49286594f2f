#include "engine/time_step.hpp"

#include <limits>
#include <map>

namespace dpm {

SafeStep safeTimeStep(const ParticleStore& particles, const ContactTable& laws,
                      const std::vector<std::unique_ptr<Wall>>& walls, const SpeciesTable& species) {
  std::map<int, double> lightest;  // per species
  for (std::size_t i = 0; i < particles.owned(); ++i) {
    const double m = particles.mass(i);
    auto [it, inserted] = lightest.emplace(particles.species[i], m);
    if (!inserted) it->second = std::min(it->second, m);
  }
  SafeStep safe{std::numeric_limits<double>::infinity(), ""};
  auto consider = [&](const PairLaw& law, double reducedMass, const std::string& pair) {
    if (law.normalStiffness <= 0) return;
    const double tc = law.contactDuration(reducedMass);
    if (tc < safe.contactDuration) safe = {tc, pair};
  };
  for (const auto& [a, ma] : lightest) {
    for (const auto& [b, mb] : lightest)
      if (a <= b) consider(laws(a, b), ma * mb / (ma + mb), species[a].name + "-" + species[b].name);
    for (const auto& w : walls) consider(laws(a, w->species()), ma, species[a].name + "-wall");
  }
  if (safe.pair.empty()) safe.contactDuration = 0;
  return safe;
}

}  // namespace dpm
