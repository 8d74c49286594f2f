#pragma once
// Contact history (the springs of ContactState) keyed by the stable ids of the two surfaces, so it follows
// the contact through re-sorting, periodic wrapping and, later, rank migration. Entries not touched in
// a step are dropped at the end of it: the contact has ended.
#include <algorithm>
#include <cstdint>
#include <unordered_map>
#include <vector>

#include "contact/contact_kernel.hpp"
#include "io/binary_stream.hpp"

namespace dpm {

class ContactHistory {
 public:
  // Pairs are stored under (smaller id, larger id), with the state as seen from the smaller id.
  static std::uint64_t pairKey(std::uint64_t a, std::uint64_t b) { return a < b ? (a << 32) | b : (b << 32) | a; }
  // Walls: bit 63 set, 11 bits of wall index, 20 bits of wall feature (mesh triangle), 32 bits of particle id.
  static std::uint64_t wallKey(std::uint64_t particle, std::size_t wall, std::uint32_t feature) {
    return (std::uint64_t{1} << 63) | (std::uint64_t(wall & 0x7FF) << 52) | (std::uint64_t(feature & 0xFFFFF) << 32) |
           (particle & 0xFFFFFFFF);
  }

  ContactState& state(std::uint64_t key, long step) {
    auto& e = entries_[key];
    e.lastStep = step;
    return e.state;
  }
  void dropEnded(long step) {
    std::erase_if(entries_, [step](const auto& kv) { return kv.second.lastStep != step; });
  }
  std::size_t size() const { return entries_.size(); }
  static bool isWallKey(std::uint64_t key) { return key >> 63; }
  template <class Visit>
  void forEach(Visit&& visit) const {
    for (const auto& [key, e] : entries_) visit(key, e.state, e.lastStep);
  }

  // Checkpoints: entries in key order, so that equal histories give equal bytes. The overlap offsets are
  // written only by a case that keeps them (simulation.initial_overlap), which then reads them too.
  void saveState(BinaryWriter& out, bool withOffsets) const {
    std::vector<std::uint64_t> keys;
    keys.reserve(entries_.size());
    for (const auto& [key, entry] : entries_) keys.push_back(key);
    std::sort(keys.begin(), keys.end());
    out.put<std::uint64_t>(keys.size());
    for (auto key : keys) {
      const Entry& e = entries_.at(key);
      out.put(key);
      out.put(e.lastStep);
      out.put(e.state.sliding);
      out.put(e.state.rolling);
      out.put(e.state.twist);
      if (withOffsets) out.put(e.state.overlapOffset);
    }
  }
  void restoreState(BinaryReader& in, bool withOffsets) {
    const std::size_t entryBytes = 2 * 8 + (withOffsets ? 8 : 7) * 8;
    const auto n = in.getCount(in.remaining() / entryBytes, "contacts for the data left");
    std::unordered_map<std::uint64_t, Entry> entries;
    entries.reserve(n);
    for (std::uint64_t k = 0; k < n; ++k) {
      const auto key = in.get<std::uint64_t>();
      Entry e;
      e.lastStep = in.get<long>();
      e.state.sliding = in.getVec3();
      e.state.rolling = in.getVec3();
      e.state.twist = in.get<double>();
      if (withOffsets) {
        e.state.overlapOffset = in.get<double>();
        if (!(e.state.overlapOffset >= 0) || !std::isfinite(e.state.overlapOffset))
          in.fail("contact " + std::to_string(key) + " has an overlap offset that is not a number >= 0");
      }
      if (!entries.emplace(key, e).second) in.fail("contact " + std::to_string(key) + " is listed twice");
    }
    entries_ = std::move(entries);
  }

 private:
  struct Entry {
    ContactState state;
    long lastStep = -1;
  };
  std::unordered_map<std::uint64_t, Entry> entries_;
};

}  // namespace dpm
