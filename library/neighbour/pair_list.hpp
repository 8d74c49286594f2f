#pragma once
// The Verlet list: every pair of particles closer than their contact distance plus a skin, found once by
// the cell search and then reused for many steps, until some particle has moved more than half the skin.
// Each pair carries its contact history, so the force loop reads it in place: no hash lookup per contact.
#include <cstdint>
#include <vector>

#include "contact/contact_kernel.hpp"

namespace dpm {

struct PairList {
  std::vector<std::uint32_t> first, second;  // particle indices; `first` is owned
  std::vector<std::uint32_t> reactionTo;     // where the reaction goes: `second`, its origin, or kNoReaction
  std::vector<ContactState> state;           // as seen from the smaller id
  std::vector<std::uint8_t> touching;        // whether the pair interacted in the last force computation
  static constexpr std::uint32_t kNoReaction = UINT32_MAX;

  void clear() {
    first.clear();
    second.clear();
    reactionTo.clear();
    state.clear();
    touching.clear();
  }
  void add(std::uint32_t i, std::uint32_t j, std::uint32_t reaction) {
    first.push_back(i);
    second.push_back(j);
    reactionTo.push_back(reaction);
    state.emplace_back();
    touching.push_back(0);
  }
  std::size_t size() const { return first.size(); }
};

}  // namespace dpm
