#pragma once
// Hand-made snapshots for the coarse-graining tests (test_cg.cpp, test_cg_cylindrical.cpp): particles and
// contacts with the forces a test chooses.
#include <random>

#include "cg/cg_snapshot.hpp"

namespace dpm::test {

inline long addParticle(CgSnapshot& s, int species, double radius, double mass, const Vec3& x,
                        const Vec3& v = Vec3::Zero(), bool held = false) {
  s.species.push_back(species);
  s.radius.push_back(radius);
  s.mass.push_back(mass);
  s.position.push_back(x);
  s.velocity.push_back(v);
  s.held.push_back(held ? 1 : 0);
  return static_cast<long>(s.size()) - 1;
}

// A contact between two particles of the snapshot, at `point`, with the force `force` on `first`.
inline void addPairContact(CgSnapshot& s, long first, long second, const Vec3& point, const Vec3& force) {
  CgContact c;
  c.first = first, c.second = second;
  c.point = point;
  c.firstCentre = s.position[static_cast<std::size_t>(first)];
  c.secondCentre = s.position[static_cast<std::size_t>(second)];
  c.force = force;
  c.normal = (c.secondCentre - c.firstCentre).normalized();
  s.hasContacts = true;
  s.contacts.push_back(c);
}

// A contact of `first` with a wall at `point`.
inline void addWallContact(CgSnapshot& s, long first, const Vec3& point, const Vec3& force) {
  CgContact c;
  c.first = first, c.second = -1;
  c.point = point;
  c.firstCentre = s.position[static_cast<std::size_t>(first)];
  c.force = force;
  c.normal = (point - c.firstCentre).normalized();
  s.hasContacts = true;
  s.contacts.push_back(c);
}

inline Vec3 normalVector(std::mt19937& rng, double sigma) {
  std::normal_distribution<double> n(0, sigma);
  return Vec3(n(rng), n(rng), n(rng));
}

}  // namespace dpm::test
