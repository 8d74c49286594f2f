#include "engine/resource_guard.hpp"

#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <map>

#include "core/text.hpp"

namespace dpm {

double machineMemoryBytes() {
  const long pages = ::sysconf(_SC_PHYS_PAGES), pageSize = ::sysconf(_SC_PAGE_SIZE);
  double bytes = pages > 0 && pageSize > 0 ? static_cast<double>(pages) * static_cast<double>(pageSize) : 0;
  std::ifstream cgroup("/sys/fs/cgroup/memory.max");  // "max" when unlimited
  std::string limit;
  if (cgroup >> limit && !limit.empty() && std::isdigit(static_cast<unsigned char>(limit[0]))) {
    const double cap = std::stod(limit);
    if (cap > 0 && (bytes == 0 || cap < bytes)) bytes = cap;
  }
  return bytes;
}

std::optional<double> parseByteSize(const std::string& text) {
  static const std::map<std::string, double> units = {
      {"", 1},      {"b", 1},     {"kb", 1e3},           {"mb", 1e6},           {"gb", 1e9},
      {"tb", 1e12}, {"kib", 1024}, {"mib", 1048576.0}, {"gib", 1073741824.0}, {"tib", 1099511627776.0}};
  std::size_t used = 0;
  double value = 0;
  try {
    value = std::stod(text, &used);
  } catch (const std::exception&) {
    return std::nullopt;
  }
  std::string unit;
  for (std::size_t k = used; k < text.size(); ++k)
    if (!std::isspace(static_cast<unsigned char>(text[k]))) unit += static_cast<char>(std::tolower(static_cast<unsigned char>(text[k])));
  const auto it = units.find(unit);
  if (it == units.end() || !std::isfinite(value) || value <= 0) return std::nullopt;
  return value * it->second;
}

std::string formatBytes(double bytes) {
  const char* names[] = {"B", "KiB", "MiB", "GiB", "TiB", "PiB", "EiB"};
  int k = 0;
  while (bytes >= 1024 && k < 6) bytes /= 1024, ++k;
  if (!std::isfinite(bytes)) return "unbounded memory";
  return formatNumber(std::round(bytes * 10) / 10) + " " + names[k];
}

void checkResources(const std::vector<std::unique_ptr<Inserter>>& inserters, bool particlesRemovedDuringRun,
                    const BuildLimits& limits, Diagnostics& errors) {
  const bool given = limits.maxMemoryBytes > 0;
  const double budget = given ? limits.maxMemoryBytes : machineMemoryBytes();
  const std::string limitName = given ? "the limit --max-memory " + formatBytes(budget)
                                      : "this machine's memory (" + formatBytes(budget) + "; --max-memory sets another limit)";
  double total = 0;
  auto refuse = [&](const SourceLocation& where, double count, const std::string& what) {
    if (!(count <= kMaxParticles))
      errors.error(where, what + " " + formatNumber(count) + " particles, more than dpmapp handles in one run (" +
                              formatNumber(kMaxParticles) + ")");
    else
      errors.error(where, what + " " + formatNumber(count) + (count == 1 ? " particle" : " particles") +
                              ", which need about " +
                              formatBytes(count * kBudgetBytesPerParticle) + " at " +
                              formatNumber(kBudgetBytesPerParticle) + " B per particle, more than " + limitName);
  };
  auto tooMany = [&](double count) {
    return !(count <= kMaxParticles) || (budget > 0 && count * kBudgetBytesPerParticle > budget);
  };
  bool reported = false;
  const PlannedParticles* latest = nullptr;
  std::vector<PlannedParticles> plans;
  plans.reserve(inserters.size());
  for (const auto& inserter : inserters) {
    PlannedParticles planned = inserter->planned();
    // With an outflow, run-time insertion is bounded by what can be present at once (if anything bounds it).
    if (inserter->actsDuringRun() && particlesRemovedDuringRun) {
      if (!planned.atOnce) continue;
      planned.count = *planned.atOnce;
      planned.basis = planned.atOnceBasis;
    }
    plans.push_back(std::move(planned));
    const PlannedParticles& plan = plans.back();
    if (tooMany(plan.count)) {
      refuse(plan.where, plan.count, "this insertion (" + plan.basis + ") would create");
      reported = true;
    }
    total += plan.count;
    latest = &plan;
  }
  // Each insertion fits on its own, but not all of them together: point at the last one.
  if (!reported && latest && tooMany(total)) refuse(latest->where, total, "the insertions together would create");
}

}  // namespace dpm
