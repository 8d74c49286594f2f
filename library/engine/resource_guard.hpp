#pragma once
// The resource guard: before anything is allocated, the particles a case will create are estimated from its
// insertion keys (lattice sites, counts, rates) and a case that would not fit in memory is refused at the key
// that asks for it, instead of allocating until the machine gives out.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/diagnostics.hpp"
#include "insertion/inserter.hpp"

namespace dpm {

struct BuildLimits {
  double maxMemoryBytes = 0;  // 0: the machine's memory (or the control group's limit, if lower)
};

// Memory budgeted per particle: the measured peak is about 400 B on dense benchmark scenes (particle arrays,
// ghosts, pair list with contact history, cells); the budget leaves room for richer laws and sparse scenes.
inline constexpr double kBudgetBytesPerParticle = 1024;
// Particle and ghost indices are 32-bit in the neighbour search and the pair list.
inline constexpr double kMaxParticles = 1e9;

// Physical memory of this machine, or the cgroup v2 limit of this process if that is lower; 0 if unknown.
double machineMemoryBytes();

// "2GB", "512 MiB", "3e9" (bytes) -> bytes; nullopt if it does not read.
std::optional<double> parseByteSize(const std::string& text);
std::string formatBytes(double bytes);

// Adds an error at the key of every insertion whose particles do not fit, or at the last one when only their
// sum does not. Run-time insertion counts only when nothing removes particles during the run (with an outflow,
// its total is not the number present at once).
void checkResources(const std::vector<std::unique_ptr<Inserter>>& inserters, bool particlesRemovedDuringRun,
                    const BuildLimits& limits, Diagnostics& errors);

}  // namespace dpm
