#pragma once
// The Verlet list: every pair of particles closer than their contact distance plus a skin, found once by
// the cell search and then reused for many steps, until some particle has moved more than half the skin.
// Each pair carries its contact history, so the force loop reads it in place: no hash lookup per contact.
// The rolling and twist springs are stored only when a law of the scene has them (pay for what is used), and
// the overlap offsets only when the case accepts initial overlaps (simulation.initial_overlap).
#include <cstdint>
#include <vector>

#include "contact/contact_kernel.hpp"

namespace dpm {

class PairList {
 public:
  static constexpr std::uint32_t kNoReaction = UINT32_MAX;
  std::vector<std::uint32_t> first, second;  // particle indices; `first` is owned
  std::vector<std::uint32_t> reactionTo;     // where the reaction goes: `second`, its origin, or kNoReaction
  std::vector<std::uint8_t> touching;        // whether the pair interacted in the last force computation

  void keepSpinHistory(bool on) { spin_ = on; }
  bool keepsSpinHistory() const { return spin_; }
  void keepOverlapOffsets(bool on) { offsets_ = on; }
  void clear() {
    first.clear();
    second.clear();
    reactionTo.clear();
  }
  void add(std::uint32_t i, std::uint32_t j, std::uint32_t reaction) {
    first.push_back(i);
    second.push_back(j);
    reactionTo.push_back(reaction);
  }
  // After the pairs are added: history storage of exactly that size, every pair not touching.
  void resetHistory() {
    const std::size_t n = first.size();
    touching.assign(n, 0);
    sliding_.assign(n, Vec3::Zero());
    rolling_.assign(spin_ ? n : 0, Vec3::Zero());
    twist_.assign(spin_ ? n : 0, 0.0);
    offset_.assign(offsets_ ? n : 0, 0.0);
  }
  std::size_t size() const { return first.size(); }

  ContactState state(std::size_t k) const {
    ContactState s;
    s.sliding = sliding_[k];
    if (spin_) s.rolling = rolling_[k], s.twist = twist_[k];
    if (offsets_) s.overlapOffset = offset_[k];
    return s;
  }
  void setState(std::size_t k, const ContactState& s) {
    sliding_[k] = s.sliding;
    if (spin_) rolling_[k] = s.rolling, twist_[k] = s.twist;
    if (offsets_) offset_[k] = s.overlapOffset;
  }

 // The history arrays, for the force loop (rolling and twist are empty without spin history).
  Vec3* sliding() { return sliding_.data(); }
  Vec3* rolling() { return rolling_.data(); }
  double* twist() { return twist_.data(); }
  // The overlap each pair had at the start, which its normal force does not count (SimulationSettings::offsetInitialOverlaps);
  // nullptr when the case accepts no initial overlap.
  double* offsets() { return offsets_ ? offset_.data() : nullptr; }
  const double* offsets() const { return offsets_ ? offset_.data() : nullptr; }

 private:
  bool spin_ = true;
  bool offsets_ = false;
  std::vector<Vec3> sliding_, rolling_;
  std::vector<double> twist_, offset_;
};

}  // namespace dpm
