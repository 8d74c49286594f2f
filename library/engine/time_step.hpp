#pragma once
// The safe time step of a case: a fraction of the shortest contact duration among the pairs that can
// touch, for the lightest particles of each species.
#include <algorithm>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "contact/contact_table.hpp"
#include "particles/particle_store.hpp"
#include "particles/species.hpp"
#include "walls/wall.hpp"

namespace dpm {

// Default step: t_c / 50 (about 1% error in restitution for the linear spring-dashpot).
inline constexpr double kDefaultStepFraction = 50;
// The default step also resolves the dashpot: (damping rate) * dt <= 0.01, which only binds for strong
// damping (restitution below about 0.3), where t_c/50 would leave errors of several percent.
inline constexpr double kDampingResolution = 0.01;
// Larger than t_c / 10 is refused unless the case allows it explicitly.
inline constexpr double kLargestStepFraction = 10;
// Initial overlaps larger than this fraction of the smaller radius are refused.
inline constexpr double kInitialOverlapTolerance = 1e-3;

struct SafeStep {
  double contactDuration = 0;  // the shortest; 0 if no pair can touch
  std::string pair;            // which pair, for messages
  double dampingRate = 0;      // the largest gn / (2 m*) of a linear law [1/s]

  // The default step: t_c / 50, or finer where the damping needs it.
  double defaultStep() const {
    const double step = contactDuration / kDefaultStepFraction;
    return dampingRate > 0 ? std::min(step, kDampingResolution / dampingRate) : step;
  }
};

// `future` lists (species, smallest radius) of particles that will be inserted during the run.
SafeStep safeTimeStep(const ParticleStore& particles, const ContactTable& laws,
                      const std::vector<std::unique_ptr<Wall>>& walls, const SpeciesTable& species,
                      const std::vector<std::pair<int, double>>& future = {});

}  // namespace dpm
