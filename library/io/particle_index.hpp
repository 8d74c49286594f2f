#pragma once
// Owned particles by id: contact records name particles by their stable ids, the store keeps them in any
// order. Built once per snapshot (ids are stable, indices move when particles are removed).
#include <cstdint>
#include <optional>
#include <unordered_map>

#include "particles/particle_store.hpp"

namespace dpm {

class ParticleIndex {
 public:
  explicit ParticleIndex(const ParticleStore& p) {
    index_.reserve(p.owned());
    for (std::size_t i = 0; i < p.owned(); ++i) index_.emplace(p.id[i], i);
  }
  std::optional<std::size_t> find(std::uint64_t id) const {
    const auto it = index_.find(id);
    if (it == index_.end()) return std::nullopt;
    return it->second;
  }

 private:
  std::unordered_map<std::uint64_t, std::size_t> index_;
};

}  // namespace dpm
