#include "cg/cg_snapshot.hpp"

#include <unordered_map>

#include "engine/simulation.hpp"

namespace dpm {

void CgSnapshot::setContacts(const std::vector<std::uint64_t>& ids, const std::vector<Record>& records) {
  std::unordered_map<std::uint64_t, long> indexOf;
  indexOf.reserve(ids.size());
  for (std::size_t i = 0; i < ids.size(); ++i) indexOf.emplace(ids[i], static_cast<long>(i));
  auto find = [&](std::uint64_t id) {
    const auto it = indexOf.find(id);
    return it == indexOf.end() ? -1L : it->second;
  };
  hasContacts = true;
  contacts.clear();
  contacts.reserve(records.size());
  for (const Record& r : records) {
    CgContact c;
    c.first = find(r.first);
    // A particle removed after the force computation (an event, a deletion) is not in the snapshot: its
    // contacts of that computation go with it.
    c.second = r.wall < 0 ? find(r.second) : -1;
    if (c.first < 0 || (r.wall < 0 && c.second < 0)) continue;
    c.point = r.point;
    c.normal = r.normal;
    c.force = r.normalForce + r.tangentialForce;
    c.firstCentre = position[static_cast<std::size_t>(c.first)];
    // A periodic partner is recorded by id, not by its image's position: its centre from the geometry.
    if (c.second >= 0)
      c.secondCentre = c.firstCentre + (radius[static_cast<std::size_t>(c.first)] +
                                        radius[static_cast<std::size_t>(c.second)] - r.overlap - r.startOffset) *
                                           r.normal;
    contacts.push_back(c);
  }
}

CgSnapshot snapshotOf(const Simulation& s, bool withContacts) {
  const ParticleStore& p = s.particles();
  const std::size_t n = p.owned();
  CgSnapshot snap;
  snap.time = s.time();
  snap.step = s.steps();
  snap.species.assign(p.species.begin(), p.species.begin() + static_cast<long>(n));
  snap.radius.assign(p.radius.begin(), p.radius.begin() + static_cast<long>(n));
  snap.position.assign(p.position.begin(), p.position.begin() + static_cast<long>(n));
  snap.velocity.assign(p.velocity.begin(), p.velocity.begin() + static_cast<long>(n));
  snap.mass.resize(n);
  snap.held.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    snap.held[i] = p.isHeld(i);
    snap.mass[i] = snap.held[i] ? 0.0 : p.mass(i);  // a held particle is boundary: it carries no mass into the fields
  }
  if (withContacts) {
    std::vector<std::uint64_t> ids(p.id.begin(), p.id.begin() + static_cast<long>(n));
    std::vector<CgSnapshot::Record> records;
    records.reserve(s.contactRecords().size());
    for (const ContactRecord& c : s.contactRecords())
      records.push_back({c.first, c.second, c.wall, c.point, c.normal, c.normalForce, c.tangentialForce, c.overlap,
                         c.startOffset});
    snap.setContacts(ids, records);
  }
  return snap;
}

}  // namespace dpm
