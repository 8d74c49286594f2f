#include "cg/cg_snapshot_reader.hpp"

#include "core/diagnostics.hpp"
#include "io/hdf5_layout.hpp"

namespace dpm {

CgSnapshotReader::CgSnapshotReader(const std::filesystem::path& path) : file_(Hdf5File::openForReading(path)) {
  const hid_t root = file_.root();
  if (!file_.hasAttribute(root, "format") || file_.stringAttribute(root, "format") != kSnapshotFormatName)
    throw RunError("'" + path.string() + "' is not a dpmapp snapshot file (an 'hdf5' output): its root attribute "
                   "'format' is not '" + std::string(kSnapshotFormatName) + "'");
  times_ = file_.readReals(root, "time");
  // A run killed while writing may leave a group beyond /time: only the complete snapshots count.
  const H5Handle snapshots = file_.openGroup(root, "snapshots");
  while (!times_.empty() && !file_.exists(snapshots.get(), snapshotGroupName(times_.size() - 1))) times_.pop_back();
}

bool CgSnapshotReader::hasContacts(std::uint64_t k) const {
  const H5Handle snapshots = file_.openGroup(file_.root(), "snapshots");
  const H5Handle g = file_.openGroup(snapshots.get(), snapshotGroupName(k));
  return file_.exists(g.get(), "contacts");
}

CgSnapshot CgSnapshotReader::read(std::uint64_t k, bool withContacts) const {
  const H5Handle snapshots = file_.openGroup(file_.root(), "snapshots");
  const H5Handle group = file_.openGroup(snapshots.get(), snapshotGroupName(k));
  const hid_t g = group.get();
  CgSnapshot s;
  s.time = times_.at(k);
  s.species = file_.readInt32s(g, "species");
  s.radius = file_.readReals(g, "radius");
  s.mass = file_.readReals(g, "mass");
  s.position = file_.readVectors(g, "position");
  s.velocity = file_.readVectors(g, "velocity");
  const std::size_t n = s.radius.size();
  if (s.species.size() != n || s.mass.size() != n || s.position.size() != n || s.velocity.size() != n)
    throw RunError("snapshot " + snapshotGroupName(k) + " of '" + file_.path().string() +
                   "' has particle datasets of different lengths");
  const auto motion = file_.exists(g, "motion") ? file_.readInt32s(g, "motion") : std::vector<std::int32_t>(n, -1);
  s.held.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    s.held[i] = motion.at(i) >= 0;
    if (s.held[i]) s.mass[i] = 0;  // boundary, as in snapshotOf
  }
  if (withContacts) {
    if (!file_.exists(g, "contacts"))
      throw RunError("snapshot " + snapshotGroupName(k) + " of '" + file_.path().string() + "' has no contacts");
    const H5Handle contacts = file_.openGroup(g, "contacts");
    const hid_t c = contacts.get();
    const auto first = file_.readUInt64s(c, "first"), second = file_.readUInt64s(c, "second");
    const auto wall = file_.readInt32s(c, "wall");
    const auto point = file_.readVectors(c, "point"), normal = file_.readVectors(c, "normal");
    const auto fn = file_.readVectors(c, "normal_force"), ft = file_.readVectors(c, "tangential_force");
    const auto overlap = file_.readReals(c, "overlap");
    const auto offset = file_.exists(c, "start_offset") ? file_.readReals(c, "start_offset")
                                                        : std::vector<double>(first.size(), 0.0);
    const std::size_t m = first.size();
    if (second.size() != m || wall.size() != m || point.size() != m || normal.size() != m || fn.size() != m ||
        ft.size() != m || overlap.size() != m || offset.size() != m)
      throw RunError("snapshot " + snapshotGroupName(k) + " of '" + file_.path().string() +
                     "' has contact datasets of different lengths");
    std::vector<CgSnapshot::Record> records(m);
    for (std::size_t j = 0; j < m; ++j)
      records[j] = {first[j], second[j], wall[j], point[j], normal[j], fn[j], ft[j], overlap[j], offset[j]};
    s.setContacts(file_.readUInt64s(g, "id"), records);
  }
  return s;
}

}  // namespace dpm
