#include "particles/particle_store.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <unordered_set>

#include "io/binary_stream.hpp"

namespace dpm {

void ParticleStore::resize(std::size_t n) {
  forEachArray([n](auto& values) { values.resize(n); });
}

std::size_t ParticleStore::addOwned(const Vec3& x, const Vec3& v, double r, double density, int speciesIndex) {
  clearGhosts();  // a change to the owned particles invalidates the ghosts; the engine makes new ones
  resize(owned_ + 1);
  // A new particle is free: it takes the first held particle's place, which moves to the end.
  const std::size_t i = mobile_;
  if (i != owned_) forEachArray([i, end = owned_](auto& values) { values[end] = values[i]; });
  const double mass = density * 4.0 / 3.0 * std::numbers::pi * r * r * r;
  position[i] = x;
  velocity[i] = v;
  angularVelocity[i].setZero();
  force[i].setZero();
  torque[i].setZero();
  radius[i] = r;
  invMass[i] = 1.0 / mass;
  invInertia[i] = 1.0 / (0.4 * mass * r * r);  // solid sphere
  species[i] = speciesIndex;
  motion[i] = kFree;
  id[i] = nextId_++;
  origin[i] = -1;
  ++owned_;
  ++mobile_;
  return i;
}

void ParticleStore::clearGhosts() { resize(owned_); }

void ParticleStore::reserve(std::size_t n) {
  forEachArray([n](auto& values) { values.reserve(n); });
}

void ParticleStore::removeOwned(std::size_t i) {
  clearGhosts();
  const auto move = [this](std::size_t from, std::size_t to) {
    if (from != to) forEachArray([from, to](auto& values) { values[to] = values[from]; });
  };
  if (i < mobile_) {  // the last free particle fills the gap, the last held one (if any) fills its place
    move(mobile_ - 1, i);
    move(owned_ - 1, mobile_ - 1);
    --mobile_;
  } else {
    move(owned_ - 1, i);
  }
  --owned_;
  resize(owned_);
}

void ParticleStore::holdBySpecies(const std::vector<std::int16_t>& motionOfSpecies) {
  clearGhosts();
  std::vector<std::uint32_t> order;
  order.reserve(owned_);
  for (int part = 0; part < 2; ++part)  // the free particles, then the held ones, each in their present order
    for (std::size_t i = 0; i < owned_; ++i) {
      const std::int16_t m = motionOfSpecies.at(static_cast<std::size_t>(species[i]));
      if ((m == kFree) == (part == 0)) order.push_back(static_cast<std::uint32_t>(i));
    }
  for (std::size_t i = 0; i < owned_; ++i) {
    motion[i] = motionOfSpecies[static_cast<std::size_t>(species[i])];
    if (motion[i] != kFree) invMass[i] = invInertia[i] = 0;  // not pushed by any force
  }
  mobile_ = owned_;  // permuteOwned checks the partition against mobile_: count after reordering
  permuteOwned(order);
}

void ParticleStore::permuteOwned(const std::vector<std::uint32_t>& order) {
  clearGhosts();
  if (order.size() != owned_) throw std::logic_error("permuteOwned: the order must list every owned particle");
  // In place, cycle by cycle (values[k] = old values[order[k]]): no copy of any array, one bit per particle.
  std::vector<bool> done(owned_);
  forEachArray([&](auto& values) {
    done.assign(owned_, false);
    for (std::size_t start = 0; start < owned_; ++start) {
      if (done[start]) continue;
      auto first = values[start];
      std::size_t k = start;
      for (;;) {
        done[k] = true;
        const std::size_t next = order[k];
        if (next == start) break;
        values[k] = values[next];
        k = next;
      }
      values[k] = first;
    }
  });
  mobile_ = countMobile();
}

// The free particles first: their count, checked.
std::size_t ParticleStore::countMobile() const {
  std::size_t n = 0;
  while (n < owned_ && motion[n] == kFree) ++n;
  for (std::size_t i = n; i < owned_; ++i)
    if (motion[i] == kFree) throw std::logic_error("particle store: a free particle after a held one");
  return n;
}

std::size_t ParticleStore::addImage(std::size_t of, const Vec3& shift) {
  const std::size_t g = size();
  resize(g + 1);
  position[g] = position[of] + shift;
  velocity[g] = velocity[of];
  angularVelocity[g] = angularVelocity[of];
  force[g].setZero();
  torque[g].setZero();
  radius[g] = radius[of];
  invMass[g] = invMass[of];
  invInertia[g] = invInertia[of];
  species[g] = species[of];
  motion[g] = motion[of];
  id[g] = id[of];
  origin[g] = of < owned_ ? static_cast<int>(of) : origin[of];
  return g;
}

void ParticleStore::saveState(BinaryWriter& out) const {
  const auto ownedOnly = [this](const auto& values) {
    return std::vector(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(owned_));
  };
  out.put<std::uint64_t>(nextId_);
  out.putArray(ownedOnly(id));
  out.putArray(ownedOnly(species));
  out.putArray(ownedOnly(radius));
  out.putArray(ownedOnly(invMass));
  out.putArray(ownedOnly(invInertia));
  out.putArray(ownedOnly(position));
  out.putArray(ownedOnly(velocity));
  out.putArray(ownedOnly(angularVelocity));
  out.putArray(ownedOnly(force));
  out.putArray(ownedOnly(torque));
  // Only when particles are held: a scene without them writes the checkpoint it wrote before they existed.
  if (mobile_ < owned_) out.putArray(ownedOnly(motion));
}

void ParticleStore::restoreState(BinaryReader& in, int speciesCount, int motionCount) {
  ParticleStore s;
  s.nextId_ = in.get<std::uint64_t>();
  s.id = in.getArray<std::uint64_t>();
  const std::size_t n = s.id.size();
  auto sameLength = [&](auto values, const char* name) {
    if (values.size() != n) in.fail(std::string("particle array '") + name + "' has " + std::to_string(values.size()) +
                                    " entries, the ids " + std::to_string(n));
    return values;
  };
  s.species = sameLength(in.getArray<int>(), "species");
  s.radius = sameLength(in.getArray<double>(), "radius");
  s.invMass = sameLength(in.getArray<double>(), "inverse mass");
  s.invInertia = sameLength(in.getArray<double>(), "inverse inertia");
  s.position = sameLength(in.getArray<Vec3>(), "position");
  s.velocity = sameLength(in.getArray<Vec3>(), "velocity");
  s.angularVelocity = sameLength(in.getArray<Vec3>(), "angular velocity");
  s.force = sameLength(in.getArray<Vec3>(), "force");
  s.torque = sameLength(in.getArray<Vec3>(), "torque");
  s.motion = in.remaining() > 0 ? sameLength(in.getArray<std::int16_t>(), "motion") : std::vector<std::int16_t>(n, kFree);
  std::unordered_set<std::uint64_t> seen;
  for (std::size_t i = 0; i < n; ++i) {
    const auto positive = [](double v) { return std::isfinite(v) && v > 0; };
    if (s.species[i] < 0 || s.species[i] >= speciesCount)
      in.fail("particle " + std::to_string(s.id[i]) + " has an unknown species index " + std::to_string(s.species[i]));
    if (s.motion[i] < kFree || s.motion[i] >= motionCount)
      in.fail("particle " + std::to_string(s.id[i]) + " has an unknown motion index " + std::to_string(s.motion[i]));
    const bool held = s.motion[i] != kFree;  // held particles have zero inverse mass and inertia
    const auto inverse = [held](double v) { return held ? v == 0 : std::isfinite(v) && v > 0; };
    if (!positive(s.radius[i]) || !inverse(s.invMass[i]) || !inverse(s.invInertia[i]))
      in.fail("particle " + std::to_string(s.id[i]) + " has a radius or mass that is not a positive number");
    if (s.id[i] >= s.nextId_ || !seen.insert(s.id[i]).second)
      in.fail("particle id " + std::to_string(s.id[i]) + " is repeated or not below the next id");
  }
  s.origin.assign(n, -1);
  s.owned_ = n;
  try {
    s.mobile_ = s.countMobile();
  } catch (const std::logic_error&) {
    in.fail("the held particles are not stored after the free ones");
  }
  *this = std::move(s);
}

}  // namespace dpm
