#include "insertion/snapshot_file.hpp"

#include "core/diagnostics.hpp"
#include "io/hdf5_layout.hpp"

namespace dpm {
RunSnapshotFile::RunSnapshotFile(const std::filesystem::path& path) : file_(Hdf5File::openForReading(path)) {
  const hid_t root = file_.root();
  if (!file_.hasAttribute(root, "format") || file_.stringAttribute(root, "format") != kSnapshotFormatName)
    throw RunError("'" + path.string() + "' is an HDF5 file but not a dpmapp snapshot file (no attribute "
                   "format = 'dpmapp-snapshots'): give the 'hdf5' output of a dpmapp run, or a CSV table");
  // /time lists the complete snapshots only (it is extended last): a snapshot cut off by a kill is not taken.
  times_ = file_.readReals(root, "time");
  if (file_.exists(root, "species")) {
    const H5Handle group = file_.openGroup(root, "species");
    for (std::size_t k = 0; file_.exists(group.get(), snapshotGroupName(k)); ++k) {
      const H5Handle one = file_.openGroup(group.get(), snapshotGroupName(k));
      species_.push_back(file_.stringAttribute(one.get(), "name"));
    }
  }
}

H5Handle RunSnapshotFile::snapshotGroup(std::uint64_t snapshot) const {
  const H5Handle snapshots = file_.openGroup(file_.root(), "snapshots");
  return file_.openGroup(snapshots.get(), snapshotGroupName(snapshot));
}

SnapshotParticles RunSnapshotFile::read(std::uint64_t snapshot) const {
  const H5Handle group = snapshotGroup(snapshot);
  const hid_t g = group.get();
  SnapshotParticles p;
  p.position = file_.readVectors(g, "position");
  p.velocity = file_.readVectors(g, "velocity");
  p.angularVelocity = file_.readVectors(g, "angular_velocity");
  p.radius = file_.readReals(g, "radius");
  p.species = file_.readInt32s(g, "species");
  const std::size_t n = p.position.size();
  // The motion column is written only by scenes with held particles.
  const auto motion = file_.exists(g, "motion") ? file_.readInt32s(g, "motion") : std::vector<std::int32_t>(n, -1);
  if (p.velocity.size() != n || p.angularVelocity.size() != n || p.radius.size() != n || p.species.size() != n ||
      motion.size() != n)
    throw RunError("snapshot " + snapshotGroupName(snapshot) + " of '" + file_.path().string() +
                   "' has columns of different lengths");
  p.held.resize(n);
  for (std::size_t i = 0; i < n; ++i) p.held[i] = motion[i] >= 0;
  return p;
}

}  // namespace dpm
