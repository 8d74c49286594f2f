#include "cg/cg_snapshot_reader.hpp"

#include "core/diagnostics.hpp"
#include "core/text.hpp"
#include "io/hdf5_layout.hpp"

namespace dpm {

CgSnapshotReader::CgSnapshotReader(const std::filesystem::path& path, const std::vector<std::string>& caseSpecies)
    : file_(path), path_(path) {
  if (file_.speciesNames() != caseSpecies)
    throw RunError("the snapshots of '" + path.string() + "' are of species " + quotedList(file_.speciesNames()) +
                   ", and the case has " + quotedList(caseSpecies) + ": coarse-grain them with the case of their run");
}

bool CgSnapshotReader::hasContacts(std::uint64_t k) const {
  return file_.file().exists(file_.snapshotGroup(k).get(), "contacts");
}

CgSnapshot CgSnapshotReader::read(std::uint64_t k, bool withContacts) const {
  const Hdf5File& f = file_.file();
  SnapshotParticles particles = file_.read(k);
  const H5Handle group = file_.snapshotGroup(k);
  const hid_t g = group.get();
  CgSnapshot s;
  s.time = times().at(k);
  s.species = std::move(particles.species);
  s.radius = std::move(particles.radius);
  s.position = std::move(particles.position);
  s.velocity = std::move(particles.velocity);
  s.held = std::move(particles.held);
  s.mass = f.readReals(g, "mass");
  const auto ids = f.readUInt64s(g, "id");
  const std::size_t n = s.radius.size();
  if (s.mass.size() != n || ids.size() != n)
    throw RunError("snapshot " + snapshotGroupName(k) + " of '" + path_.string() + "' has columns of different lengths");
  for (std::size_t i = 0; i < n; ++i)
    if (s.held[i]) s.mass[i] = 0;  // boundary, as in snapshotOf
  if (!withContacts) return s;
  if (!f.exists(g, "contacts"))
    throw RunError("snapshot " + snapshotGroupName(k) + " of '" + path_.string() + "' has no contacts");
  const H5Handle contacts = f.openGroup(g, "contacts");
  const hid_t c = contacts.get();
  const auto first = f.readUInt64s(c, "first"), second = f.readUInt64s(c, "second");
  const auto wall = f.readInt32s(c, "wall");
  const auto point = f.readVectors(c, "point"), normal = f.readVectors(c, "normal");
  const auto fn = f.readVectors(c, "normal_force"), ft = f.readVectors(c, "tangential_force");
  const auto overlap = f.readReals(c, "overlap");
  // Files written before the initial-overlap offsets were recorded have none: 0.
  const auto offset = f.exists(c, "start_offset") ? f.readReals(c, "start_offset") : std::vector<double>(first.size(), 0.0);
  const std::size_t m = first.size();
  if (second.size() != m || wall.size() != m || point.size() != m || normal.size() != m || fn.size() != m ||
      ft.size() != m || overlap.size() != m || offset.size() != m)
    throw RunError("snapshot " + snapshotGroupName(k) + " of '" + path_.string() +
                   "' has contact datasets of different lengths");
  std::vector<CgSnapshot::Record> records(m);
  for (std::size_t j = 0; j < m; ++j)
    records[j] = {first[j], second[j], wall[j], point[j], normal[j], fn[j], ft[j], overlap[j], offset[j]};
  s.setContacts(ids, records);
  return s;
}

}  // namespace dpm
