#include "engine/time_step.hpp"

#include <limits>
#include <map>

namespace dpm {

SafeStep safeTimeStep(const ParticleStore& particles, const ContactTable& laws,
                      const std::vector<std::unique_ptr<Wall>>& walls, const SpeciesTable& species,
                      const std::vector<std::pair<int, double>>& future) {
  // The smallest particle of each species has the shortest contacts (t_c grows with size for both laws).
  struct Smallest {
    double mass, radius;
  };
  std::map<int, Smallest> smallest;
  for (std::size_t i = 0; i < particles.owned(); ++i) {
    const Smallest candidate{particles.mass(i), particles.radius[i]};
    auto [it, inserted] = smallest.emplace(particles.species[i], candidate);
    if (!inserted && candidate.radius < it->second.radius) it->second = candidate;
  }
  for (const auto& [sp, r] : future) {
    const Smallest candidate{species[sp].density * 4.0 / 3.0 * 3.14159265358979323846 * r * r * r, r};
    auto [it, inserted] = smallest.emplace(sp, candidate);
    if (!inserted && candidate.radius < it->second.radius) it->second = candidate;
  }
  SafeStep safe{std::numeric_limits<double>::infinity(), "", 0};
  auto consider = [&](const PairLaw& law, double reducedMass, double reducedRadius, const std::string& pair) {
    if (law.normal == NormalModel::LinearSpringDashpot && law.normalStiffness <= 0) return;
    const double tc = law.contactDuration(reducedMass, reducedRadius);
    if (tc < safe.contactDuration) {
      safe.contactDuration = tc;
      safe.pair = pair;
    }
    if (law.normal == NormalModel::LinearSpringDashpot) {
      const double damping = law.perReducedMass ? law.normalDamping * reducedMass : law.normalDamping;
      safe.dampingRate = std::max(safe.dampingRate, damping / (2 * reducedMass));
    }
  };
  for (const auto& [a, sa] : smallest) {
    for (const auto& [b, sb] : smallest)
      if (a <= b)
        consider(laws(a, b), sa.mass * sb.mass / (sa.mass + sb.mass), sa.radius * sb.radius / (sa.radius + sb.radius),
                 species[a].name + "-" + species[b].name);
    for (const auto& w : walls) consider(laws(a, w->species()), sa.mass, sa.radius, species[a].name + "-wall");
  }
  if (safe.pair.empty()) safe.contactDuration = 0;
  return safe;
}

}  // namespace dpm
