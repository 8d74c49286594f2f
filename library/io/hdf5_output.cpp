// Output 'hdf5': particles (and, by default, their contacts) of every snapshot in one HDF5 file, for
// analysis scripts (h5py, MATLAB, ...). Layout: docs/output-layout.md; a change to it raises
// kLayoutVersion. The file is opened, appended to, flushed and closed around each snapshot, so a run
// that is killed between snapshots leaves a readable file with every finished snapshot; /time and /step
// are extended last, so their length is the number of complete snapshots.
#include <numbers>

#include "core/diagnostics.hpp"
#include "engine/build_context.hpp"
#include "engine/simulation.hpp"
#include "io/binary_stream.hpp"
#include "io/case_record.hpp"
#include "io/hdf5_file.hpp"
#include "io/hdf5_layout.hpp"
#include "io/output.hpp"
#include "io/snapshot_schedule.hpp"
#include "params/common_specs.hpp"
#include "registry/factory.hpp"

namespace dpm {
namespace {

constexpr std::int32_t kLayoutVersion = 1;
constexpr std::uint32_t kStateVersion = 1;

// The number a snapshot group's name stands for, or -1 for any other name.
long long snapshotNumber(const std::string& name) {
  if (name.empty() || name.size() > 12 || name.find_first_not_of("0123456789") != std::string::npos) return -1;
  return std::stoll(name);
}

void writeParticles(const Hdf5File& f, hid_t group, const ParticleStore& p, const SpeciesTable& table) {
  const std::size_t n = p.owned();
  std::vector<std::uint64_t> id(p.id.begin(), p.id.begin() + static_cast<long>(n));
  std::vector<std::int32_t> species(p.species.begin(), p.species.begin() + static_cast<long>(n));
  std::vector<double> radius(p.radius.begin(), p.radius.begin() + static_cast<long>(n)), mass(n), inertia(n);
  // A held particle is not pushed (zero inverse mass): its mass is that of its size and species density.
  for (std::size_t i = 0; i < n; ++i) {
    const double r = p.radius[i];
    mass[i] = p.isHeld(i) ? table[p.species[i]].density * 4.0 / 3.0 * std::numbers::pi * r * r * r : p.mass(i);
    inertia[i] = p.isHeld(i) ? 0.4 * mass[i] * r * r : 1.0 / p.invInertia[i];
  }
  auto owned = [n](const std::vector<Vec3>& v) { return std::vector<Vec3>(v.begin(), v.begin() + static_cast<long>(n)); };
  f.writeColumn(group, "id", id, "1", "stable particle id (unique, never reused)");
  f.writeColumn(group, "species", species, "1", "index of the particle's species in the case's species list (0-based)");
  f.writeColumn(group, "radius", radius, "m", "particle radius");
  f.writeColumn(group, "mass", mass, "kg", "particle mass");
  if (p.mobile() < n) {  // only in scenes with held particles
    std::vector<std::int32_t> motion(p.motion.begin(), p.motion.begin() + static_cast<long>(n));
    f.writeColumn(group, "motion", motion, "1",
                  "index of the motion in the case's motions list that holds the particle (0-based), -1 for a free one");
  }
  f.writeColumn(group, "moment_of_inertia", inertia, "kg m^2", "moment of inertia about any axis through the centre (a sphere)");
  f.writeVectors(group, "position", owned(p.position), "m", "centre of the particle");
  f.writeVectors(group, "velocity", owned(p.velocity), "m/s", "velocity of the centre");
  f.writeVectors(group, "angular_velocity", owned(p.angularVelocity), "rad/s", "angular velocity");
  f.writeVectors(group, "force", owned(p.force), "N", "total force on the particle (contacts and gravity)");
  f.writeVectors(group, "torque", owned(p.torque), "N m", "total torque on the particle about its centre");
}

// The walls' state in a snapshot, one row per wall in the case's order: where each is, how it moves, and the
// force and torque the particles exerted on it in the last step.
void writeWalls(const Hdf5File& f, hid_t snapshot, const std::vector<std::unique_ptr<Wall>>& walls) {
  const H5Handle group = f.createGroup(snapshot, "walls");
  const std::size_t n = walls.size();
  std::vector<Vec3> reference(n), velocity(n), angularVelocity(n), force(n), torque(n), axisX(n), axisY(n), axisZ(n);
  for (std::size_t k = 0; k < n; ++k) {
    const Wall& w = *walls[k];
    reference[k] = w.reference();
    velocity[k] = w.velocity();
    angularVelocity[k] = w.angularVelocity();
    force[k] = w.force;
    torque[k] = w.torque;
    axisX[k] = w.rotation().col(0), axisY[k] = w.rotation().col(1), axisZ[k] = w.rotation().col(2);
  }
  const hid_t g = group.get();
  f.writeVectors(g, "reference", reference, "m", "the wall's reference point (its origin as declared, moved with it)");
  f.writeVectors(g, "velocity", velocity, "m/s", "velocity of the reference point");
  f.writeVectors(g, "angular_velocity", angularVelocity, "rad/s", "angular velocity about the reference point");
  f.writeVectors(g, "body_x", axisX, "1", "the wall's body x axis in the world frame (first column of its rotation)");
  f.writeVectors(g, "body_y", axisY, "1", "the wall's body y axis in the world frame");
  f.writeVectors(g, "body_z", axisZ, "1", "the wall's body z axis in the world frame");
  f.writeVectors(g, "force", force, "N", "force the particles exerted on the wall in the last step");
  f.writeVectors(g, "torque", torque, "N m", "torque the particles exerted on the wall about its reference point");
}

// The case's species, once per file: /species/<index> with the material's name and properties as attributes.
void writeSpecies(const Hdf5File& f, const SpeciesTable& species) {
  const H5Handle group = f.createGroup(f.root(), "species");
  for (int k = 0; k < species.size(); ++k) {
    const Species& s = species[k];
    const H5Handle one = f.createGroup(group.get(), snapshotGroupName(static_cast<std::uint64_t>(k)));
    f.setAttribute(one.get(), "name", s.name);
    f.setAttribute(one.get(), "density", s.density);
    f.setAttribute(one.get(), "youngs_modulus", s.youngsModulus);
    f.setAttribute(one.get(), "poisson_ratio", s.poissonRatio);
    f.setAttribute(one.get(), "rigid", std::int32_t{s.rigid ? 1 : 0});
  }
}

// The case, once per file: /case with the case as given, its format and path, and the effective case (the
// run folder's case.<format> and run.yaml), so that the file says what ran without the folder beside it.
void writeCase(const Hdf5File& f, const CaseRecord& record) {
  const H5Handle group = f.createGroup(f.root(), "case");
  f.setAttribute(group.get(), "text", record.text);
  f.setAttribute(group.get(), "format", record.format);
  f.setAttribute(group.get(), "path", record.path);
  f.setAttribute(group.get(), "effective", record.effective);
}

void writeContacts(const Hdf5File& f, hid_t snapshot, const std::vector<ContactRecord>& contacts) {
  const H5Handle group = f.createGroup(snapshot, "contacts");
  const std::size_t n = contacts.size();
  std::vector<std::uint64_t> first(n), second(n);
  std::vector<std::int32_t> wall(n);
  std::vector<Vec3> point(n), normal(n), normalForce(n), tangentialForce(n);
  std::vector<double> overlap(n), startOffset(n);
  for (std::size_t k = 0; k < n; ++k) {
    const ContactRecord& c = contacts[k];
    first[k] = c.first;
    second[k] = c.wall >= 0 ? 0 : c.second;
    wall[k] = c.wall;
    point[k] = c.point;
    normal[k] = c.normal;
    normalForce[k] = c.normalForce;
    tangentialForce[k] = c.tangentialForce;
    overlap[k] = c.overlap;
    startOffset[k] = c.startOffset;
  }
  const hid_t g = group.get();
  f.writeColumn(g, "first", first, "1", "id of the particle the forces act on");
  f.writeColumn(g, "second", second, "1", "id of the other particle (0 for a wall contact: see 'wall')");
  f.writeColumn(g, "wall", wall, "1", "index of the wall in the case's wall list (0-based), -1 between two particles");
  f.writeVectors(g, "point", point, "m", "contact point, in the middle of the overlap");
  f.writeVectors(g, "normal", normal, "1", "unit normal from 'first' towards 'second' (or the wall)");
  f.writeVectors(g, "normal_force", normalForce, "N", "force on 'first' along the normal (the reaction acts on 'second')");
  f.writeVectors(g, "tangential_force", tangentialForce, "N", "force on 'first' across the normal (friction)");
  f.writeColumn(g, "overlap", overlap, "m", "overlap of the two surfaces (negative: apart, within an adhesion range)");
  f.writeColumn(g, "start_offset", startOffset, "m",
                "the part of the overlap the initial-overlap offset takes out of the force law (0 without it): the "
                "centres are r1 + r2 - overlap - start_offset apart");
}

class Hdf5Output final : public Output {
 public:
  Hdf5Output(const Params& p, double endTime)
      : schedule_(p, {.interval = endTime / 100}), file_(p.string("file")), contacts_(p.boolean("contacts")) {}

  std::vector<std::string> fileNames() const override { return {file_}; }
  void open(const std::filesystem::path& folder) override {
    path_ = folder / file_;
    Hdf5File f = Hdf5File::create(path_);
    f.setAttribute(f.root(), "format", std::string(kSnapshotFormatName));
    f.setAttribute(f.root(), "layout_version", kLayoutVersion);
    f.setAttribute(f.root(), "dpmapp_version", std::string(DPM_VERSION));  // both set by library/CMakeLists.txt
    f.setAttribute(f.root(), "dpmapp_git_revision", std::string(DPM_GIT_REVISION));
    f.createSeries(f.root(), "time", H5T_IEEE_F64LE, "s", "simulated time of each snapshot");
    f.createSeries(f.root(), "step", H5T_STD_I64LE, "1", "time step number of each snapshot");
    f.createGroup(f.root(), "snapshots");
    if (const auto record = readCaseRecord(folder)) writeCase(f, *record);
    f.flushAndClose();
  }
  bool due(const Simulation& s) override { return schedule_.due(s); }
  bool needsContacts(double time, long step, double dt, bool last) const override {
    return contacts_ && (last || schedule_.wouldBeDue(time, step, dt));
  }
  void write(const Simulation& s) override {
    if (!schedule_.claim(s.steps())) return;
    Hdf5File f = Hdf5File::openForAppend(path_);
    if (count_ == 0) writeSpecies(f, s.species());  // the first snapshot; a resumed run has it already
    {
      const H5Handle snapshots = f.openGroup(f.root(), "snapshots");
      const H5Handle group = f.createGroup(snapshots.get(), snapshotGroupName(count_));
      f.setAttribute(group.get(), "time", s.time());
      f.setAttribute(group.get(), "step", std::int64_t{s.steps()});
      writeParticles(f, group.get(), s.particles(), s.species());
      writeWalls(f, group.get(), s.walls());
      if (contacts_) writeContacts(f, group.get(), s.contactRecords());
    }
    // Last: a snapshot counts once /time and /step list it.
    f.appendToSeries(f.root(), "time", s.time());
    f.appendToSeries(f.root(), "step", std::int64_t{s.steps()});
    f.flushAndClose();
    ++count_;
  }
  std::vector<std::filesystem::path> close(const Simulation&) override { return {path_}; }

  void saveState(BinaryWriter& out) const override {
    BinaryWriter state;
    state.put<std::uint32_t>(kStateVersion);
    schedule_.saveState(state);
    state.put<std::uint64_t>(count_);
    out.putSection("hdf5", state);
  }

  void resume(const std::filesystem::path& folder, BinaryReader& in) override {
    BinaryReader state = in.section("hdf5");
    state.expectVersion(kStateVersion, "hdf5 output");
    schedule_.resume(state);
    const auto count = state.getCount(kMaxSnapshots, "hdf5 snapshots");
    state.expectEnd();

    path_ = folder / file_;
    if (!std::filesystem::exists(path_))
      throw RunError("cannot continue the hdf5 output: '" + path_.string() + "' is missing");
    Hdf5File f = Hdf5File::openForAppend(path_);
    if (!f.hasAttribute(f.root(), "format") || f.stringAttribute(f.root(), "format") != kSnapshotFormatName)
      throw RunError("cannot continue '" + path_.string() + "': it is not a dpmapp snapshot file");
    const auto listed = f.seriesLength(f.root(), "time");
    if (listed < count)
      throw RunError("cannot continue '" + path_.string() + "': it lists " + std::to_string(listed) +
                     " snapshots, fewer than the " + std::to_string(count) + " it had at the checkpoint");
    {
      // Snapshots the stopped run wrote after the checkpoint (complete or not) go; the restart writes
      // them again. HDF5 does not give the space back: h5repack compacts the file if that matters.
      const H5Handle snapshots = f.openGroup(f.root(), "snapshots");
      for (const auto& name : f.children(snapshots.get()))
        if (const long long number = snapshotNumber(name); number >= 0 && static_cast<std::uint64_t>(number) >= count)
          f.remove(snapshots.get(), name);
    }
    f.resizeSeries(f.root(), "time", count);
    f.resizeSeries(f.root(), "step", count);
    f.flushAndClose();
    count_ = count;
  }

 private:
  SnapshotSchedule schedule_;
  std::string file_;
  bool contacts_;
  std::filesystem::path path_;
  std::uint64_t count_ = 0;  // complete snapshots in the file; numbers the next group
};

}  // namespace

void registerHdf5Output(Catalog& catalog) {
  catalog.kind("output", "");
  Spec s("hdf5",
         "one HDF5 file with every snapshot: particles (id, species, radius, mass, position, velocity, angular "
         "velocity, force, torque) and their contacts, each dataset with its unit, the walls' state, the species, and the "
         "case as given and as run (/case)");
  s.string("file", "file name inside the run folder").byDefault("particles.h5");
  declareScheduleKeys(s, "snapshots", "end_time/100");
  s.boolean("contacts", "write each snapshot's contacts (pairs, points, normals, forces, overlaps)").byDefault("true");
  Factory<Output>::add(catalog, "output", std::move(s), [](const Params& p, BuildContext& context) {
    requirePlainFileName(p, "file");
    requireOneSchedule(p);
    return std::make_unique<Hdf5Output>(p, context.endTime);
  });
}

}  // namespace dpm
