#include "insertion/snapshot_file.hpp"

#include <cstdio>

#include "core/diagnostics.hpp"

namespace dpm {
namespace {

// The snapshot and species groups are named by their number, six digits (hdf5_output.cpp).
std::string groupName(std::uint64_t k) {
  char name[32];
  std::snprintf(name, sizeof name, "%06llu", static_cast<unsigned long long>(k));
  return name;
}

}  // namespace

RunSnapshotFile::RunSnapshotFile(const std::filesystem::path& path) : file_(Hdf5File::openForReading(path)) {
  const hid_t root = file_.root();
  if (!file_.hasAttribute(root, "format") || file_.stringAttribute(root, "format") != "dpmapp-snapshots")
    throw RunError("'" + path.string() + "' is an HDF5 file but not a dpmapp snapshot file (no attribute "
                   "format = 'dpmapp-snapshots'): give the 'hdf5' output of a dpmapp run, or a CSV table");
  // /time lists the complete snapshots only (it is extended last): a snapshot cut off by a kill is not taken.
  times_ = file_.readReals(root, "time");
  if (file_.exists(root, "species")) {
    const H5Handle group = file_.openGroup(root, "species");
    for (std::size_t k = 0; file_.exists(group.get(), groupName(k)); ++k) {
      const H5Handle one = file_.openGroup(group.get(), groupName(k));
      species_.push_back(file_.stringAttribute(one.get(), "name"));
    }
  }
}

SnapshotParticles RunSnapshotFile::read(std::uint64_t snapshot) const {
  const H5Handle snapshots = file_.openGroup(file_.root(), "snapshots");
  const H5Handle group = file_.openGroup(snapshots.get(), groupName(snapshot));
  const hid_t g = group.get();
  SnapshotParticles p;
  p.position = file_.readVectors(g, "position");
  p.velocity = file_.readVectors(g, "velocity");
  p.angularVelocity = file_.readVectors(g, "angular_velocity");
  p.radius = file_.readReals(g, "radius");
  p.species = file_.readInt32s(g, "species");
  const std::size_t n = p.position.size();
  p.held.assign(n, 0);
  if (file_.exists(g, "motion")) {  // written only by scenes with held particles
    const auto motion = file_.readInt32s(g, "motion");
    for (std::size_t i = 0; i < n && i < motion.size(); ++i) p.held[i] = motion[i] >= 0;
    if (motion.size() != n) throw RunError("snapshot " + groupName(snapshot) + " of '" + file_.path().string() +
                                           "' has columns of different lengths");
  }
  if (p.velocity.size() != n || p.angularVelocity.size() != n || p.radius.size() != n || p.species.size() != n)
    throw RunError("snapshot " + groupName(snapshot) + " of '" + file_.path().string() +
                   "' has columns of different lengths");
  return p;
}

}  // namespace dpm
