// Insertion 'from_file', from one of two sources. (1) A snapshot of a dpmapp 'hdf5' output (recognised by the
// HDF5 signature of the file, whatever its name): positions, radii, velocities, angular velocities and species
// exactly as the source run wrote them, its species mapped to this case's by name; the run records the file
// (BuildContext::sources) so that its folder says where it started from. (2) A CSV table: a header row naming the columns (in any order; a cell may carry its SI unit
// as dpmapp's own CSV outputs write it, "x [m]"), then one particle per row. Required: x, y, z, radius;
// optional: vx, vy, vz, wx, wy, wz, species (a name, or an index from 0, of the case's species). The whole file
// is read and checked when the case is built (every problem names the file, row and column), so a bad table
// never starts a run.
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <optional>
#include <fstream>
#include <map>
#include <sstream>

#include "core/diagnostics.hpp"
#include "core/periodic_wrap.hpp"
#include "core/text.hpp"
#include "engine/build_context.hpp"
#include "insertion/file_insertion.hpp"
#include "insertion/inserter.hpp"
#include "insertion/snapshot_file.hpp"
#include "io/file_checksum.hpp"
#include "registry/factory.hpp"

namespace dpm {
namespace {

struct Row {
  Vec3 x, v, w;
  double radius;
  int species;
};

// A whole cell as a number (nothing left over), or nullopt.
std::optional<double> parseNumber(const std::string& cell) {
  if (cell.empty()) return std::nullopt;
  char* end = nullptr;
  const double value = std::strtod(cell.c_str(), &end);
  if (end != cell.c_str() + cell.size()) return std::nullopt;
  return value;
}

std::vector<std::string> splitCells(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream in(line);
  std::string cell;
  while (std::getline(in, cell, ',')) cells.push_back(trim(cell));
  if (!line.empty() && line.back() == ',') cells.emplace_back();
  return cells;
}

// The column name before an optional " [unit]", and the unit ("" when none).
std::pair<std::string, std::string> nameAndUnit(const std::string& cell) {
  const auto open = cell.find('[');
  if (open == std::string::npos || cell.back() != ']') return {cell, ""};
  return {trim(cell.substr(0, open)), trim(cell.substr(open + 1, cell.size() - open - 2))};
}

const std::map<std::string, std::string> kColumns = {
    {"x", "m"},      {"y", "m"},      {"z", "m"},      {"radius", "m"},  {"vx", "m/s"},   {"vy", "m/s"},
    {"vz", "m/s"},   {"wx", "rad/s"}, {"wy", "rad/s"}, {"wz", "rad/s"},  {"species", ""}};

// Along a periodic axis a position is wrapped into the domain: a periodic run wraps its particles only when its
// neighbour list is rebuilt, so its snapshots hold centres up to half the skin beyond a periodic face.
Vec3 wrapPeriodic(const BuildContext& context, Vec3 x) {
  for (int a = 0; a < 3; ++a) {
    if (!context.topology.periodic[static_cast<std::size_t>(a)]) continue;
    x[a] = wrapIntoPeriod(x[a], context.domain.min[a], context.domain.size()[a]);
  }
  return x;
}

class FileInsertion final : public Inserter {
 public:
  FileInsertion(const Params& p, BuildContext& context) : where_(p.whereOf("file")) {
    const std::string name = p.string("file");
    const std::filesystem::path path = context.caseFolder / name;  // an absolute name stays itself
    if (!std::filesystem::exists(path))
      throw CaseError(where_, "the file '" + path.string() + "' does not exist" +
                                  (name.ends_with(".h5") || name.ends_with(".hdf5") ? ": has the run that writes it (its 'hdf5' output) been made?" : ""));
    if (isHdf5(path)) {
      readSnapshot(p, context, name, path);
    } else {
      for (const char* key : {"snapshot", "snapshot_time", "checksum"})
        if (p.has(key)) throw CaseError(p.whereOf(key), std::string("'") + key + "' is for an HDF5 source; '" + name +
                                                           "' is read as a CSV table");
      readTable(p, context, name, path);
    }
  }

  PlannedParticles planned() const override { return {static_cast<double>(rows_.size()), where_, basis_, std::nullopt, {}}; }
  void insert(ParticleStore& particles, BuildContext& context) override {
    for (const Row& r : rows_) {
      const auto i = particles.addOwned(r.x, r.v, r.radius, context.species[r.species].density, r.species);
      particles.angularVelocity[i] = r.w;
    }
  }

 private:
  static bool isHdf5(const std::filesystem::path& path) {
    char signature[8] = {};
    std::ifstream(path, std::ios::binary).read(signature, sizeof signature);
    return std::string(signature, sizeof signature) == std::string("\x89HDF\r\n\x1a\n", 8);
  }

  void readSnapshot(const Params& p, BuildContext& context, const std::string& name, const std::filesystem::path& path) {
    if (p.has("snapshot") && p.has("snapshot_time"))
      throw CaseError(p.whereOf("snapshot_time"), "give either 'snapshot' or 'snapshot_time', not both");
    SceneSource source;
    source.file = std::filesystem::absolute(path).lexically_normal();
    try {
      source.checksum = fileChecksum(path);
      if (p.has("checksum") && p.string("checksum") != source.checksum)
        throw CaseError(p.whereOf("checksum"), "'" + name + "' is not the file this case was set up with: its checksum is " +
                                                   source.checksum + ", the case expects " + p.string("checksum") +
                                                   " (the source run was made again or changed; check it, then update 'checksum')");
      const RunSnapshotFile file(path);
      const auto& times = file.times();
      if (times.empty()) throw CaseError(where_, "'" + name + "' has no complete snapshot");
      const auto count = static_cast<long long>(times.size());
      long long index = count - 1;
      if (p.has("snapshot")) {
        const long long asked = p.integer("snapshot");
        index = asked < 0 ? count + asked : asked;
        if (index < 0 || index >= count)
          throw CaseError(p.whereOf("snapshot"), "snapshot " + std::to_string(asked) + " is not in '" + name + "': it has " +
                                                     std::to_string(count) + " snapshots (0 to " + std::to_string(count - 1) +
                                                     ", or -1 to -" + std::to_string(count) + " from the last)");
      } else if (p.has("snapshot_time")) {
        const double t = p.real("snapshot_time");
        index = -1;
        while (index + 1 < count && times[static_cast<std::size_t>(index + 1)] <= t) ++index;
        if (index < 0)
          throw CaseError(p.whereOf("snapshot_time"), "'" + name + "' has no snapshot at or before t = " + formatNumber(t) +
                                                          " s: its first is at t = " + formatNumber(times.front()) + " s");
      }
      const SnapshotParticles s = file.read(static_cast<std::uint64_t>(index));
      const bool keepHeld = p.string("held") == "keep";
      const Vec3 shift = p.vector("shift");
      // The source's species by this case's index (-1: not in this case), checked for the particles taken only.
      std::vector<int> caseSpecies;
      for (const auto& speciesName : file.speciesNames()) caseSpecies.push_back(context.species.index(speciesName));
      std::vector<std::string> caseNames;
      for (int k = 0; k < context.species.size(); ++k) caseNames.push_back(context.species[k].name);
      for (std::size_t i = 0; i < s.position.size(); ++i) {
        if (s.held[i] && !keepHeld) continue;
        const auto from = static_cast<std::size_t>(s.species[i]);
        if (s.species[i] < 0 || from >= caseSpecies.size())
          throw CaseError(where_, "'" + name + "': a particle of snapshot " + std::to_string(index) + " has species index " +
                                      std::to_string(s.species[i]) + ", which the file does not list under /species");
        if (caseSpecies[from] < 0) {
          const std::string& missing = file.speciesNames()[from];
          const std::string guess = closestMatch(missing, caseNames);
          throw CaseError(where_, "'" + name + "' has particles of species '" + missing + "', which this case does not "
                                      "declare" + (guess.empty() ? "" : "; did you mean '" + guess + "'?") +
                                      " (species are matched by name; this case has " + quotedList(caseNames) + ")");
        }
        Row r{wrapPeriodic(context, s.position[i] + shift), s.velocity[i], s.angularVelocity[i], s.radius[i], caseSpecies[from]};
        if (!context.domain.contains(r.x))
          throw CaseError(where_, "'" + name + "': the centre " + formatVector(r.x) + " m of a particle of snapshot " +
                                      std::to_string(index) + " lies outside the domain; enlarge 'simulation.domain' or "
                                      "give a 'shift'");
        rows_.push_back(r);
      }
      if (rows_.empty())
        throw CaseError(where_, "snapshot " + std::to_string(index) + " of '" + name + "' has no particles to take" +
                                    (keepHeld ? "" : " (held ones are skipped: 'held: keep' takes them)"));
      source.snapshot = static_cast<std::uint64_t>(index);
      source.snapshots = times.size();
      source.snapshotTime = times[static_cast<std::size_t>(index)];
      source.finalTime = times.back();
      source.particles = rows_.size();
      basis_ = "particles of the snapshot";
    } catch (const RunError& e) {
      throw CaseError(where_, e.what());
    }
    context.sources.push_back(source);
  }

  void readTable(const Params& p, BuildContext& context, const std::string& name, const std::filesystem::path& path) {
    std::ifstream in(path);
    if (!in) throw CaseError(where_, "cannot read the particle table '" + path.string() + "'");
    const int fallback = p.has("species") ? context.speciesIndex(p, "species") : -1;
    const Vec3 shift = p.vector("shift");
    std::string line;
    long lineNumber = 0;
    std::map<std::string, std::size_t> column;
    auto fail = [&](const std::string& what) {
      throw CaseError(where_, "'" + name + "' line " + std::to_string(lineNumber) + ": " + what);
    };
    while (std::getline(in, line)) {
      ++lineNumber;
      if (!line.empty() && line.back() == '\r') line.pop_back();
      if (trim(line).empty() || line[0] == '#') continue;
      const auto cells = splitCells(line);
      if (column.empty()) {  // the header
        for (std::size_t k = 0; k < cells.size(); ++k) {
          const auto [key, unit] = nameAndUnit(cells[k]);
          const auto known = kColumns.find(key);
          if (known == kColumns.end()) continue;  // other columns (id, mass, force, ...) are not needed
          if (!unit.empty() && unit != known->second && !(key == "species" && unit == "1"))
            fail("column '" + key + "' is in [" + unit + "]; give it in SI units, [" + known->second + "]");
          if (!column.emplace(key, k).second) fail("column '" + key + "' is given twice");
        }
        for (const char* required : {"x", "y", "z", "radius"})
          if (!column.count(required))
            fail(std::string("the header has no column '") + required + "' (needed: x, y, z, radius; optional: vx, vy, "
                 "vz, wx, wy, wz, species)");
        if (!column.count("species") && fallback < 0)
          fail("the table has no 'species' column: give the species of its particles with the key 'species'");
        continue;
      }
      if (cells.size() < column.size()) fail("has " + std::to_string(cells.size()) + " cells, fewer than the header's columns");
      auto number = [&](const char* key, double otherwise) {
        const auto at = column.find(key);
        if (at == column.end()) return otherwise;
        const auto value = parseNumber(cells.at(at->second));
        if (!value) fail(std::string("'") + key + "' is not a number: '" + cells.at(at->second) + "'");
        return *value;
      };
      Row r;
      r.x = Vec3(number("x", 0), number("y", 0), number("z", 0)) + shift;
      r.radius = number("radius", 0);
      r.v = Vec3(number("vx", 0), number("vy", 0), number("vz", 0));
      r.w = Vec3(number("wx", 0), number("wy", 0), number("wz", 0));
      r.species = fallback;
      if (const auto at = column.find("species"); at != column.end()) {
        const std::string& s = cells.at(at->second);
        if (const auto index = parseNumber(s)) {
          if (*index < 0 || *index >= context.species.size() || *index != std::floor(*index))
            fail("species index " + s + " is not one of the case's species (0 to " +
                 std::to_string(context.species.size() - 1) + ")");
          r.species = static_cast<int>(*index);
        } else {
          r.species = context.species.index(s);
          if (r.species < 0) fail("unknown species '" + s + "'");
        }
      }
      if (!(r.radius > 0) || !std::isfinite(r.radius)) fail("the radius must be a positive number");
      if (!r.x.allFinite() || !r.v.allFinite() || !r.w.allFinite()) fail("a value is not finite");
      r.x = wrapPeriodic(context, r.x);
      if (!context.domain.contains(r.x))
        fail("the particle's centre " + formatVector(r.x) +
             " m lies outside the domain; enlarge 'simulation.domain' or give a 'shift'");
      rows_.push_back(r);
    }
    if (column.empty()) throw CaseError(where_, "the particle table '" + name + "' is empty");
    if (rows_.empty()) throw CaseError(where_, "the particle table '" + name + "' has a header but no particles");
  }

  std::vector<Row> rows_;
  SourceLocation where_;
  std::string basis_ = "rows of the table";
};

}  // namespace

void registerFileInsertion(Catalog& catalog) {
  Spec s("from_file", "particles read from a snapshot of a dpmapp 'hdf5' output (another run's particles.h5: "
                      "positions, radii, velocities, angular velocities, species by name) or from a CSV table (header "
                      "x, y, z, radius; optional vx, vy, vz, wx, wy, wz, species; units as dpmapp writes them, e.g. "
                      "'x [m]', SI only): a packing prepared once and reused");
  s.string("file", "the HDF5 file (recognised by its content) or the CSV table, relative to the case file's folder");
  s.reference("species", "species", "CSV: species of every particle when the table has no 'species' column").optional();
  s.vector("shift", Dimension::Length(), "a translation added to every position").byDefault("0 0 0");
  s.integer("snapshot", "HDF5: which snapshot, from 0 (negative: from the last, -1 the last); default the last").optional();
  s.real("snapshot_time", Dimension::Time(), "HDF5: the last snapshot at or before this time (instead of 'snapshot')")
      .optional();
  s.choice("held", {"skip", "keep"},
           "HDF5: particles the source run held (a rough base): skipped (the case makes its own), or kept as "
           "particles of their species (held again if this case's motions hold that species)")
      .byDefault("skip");
  s.string("checksum", "HDF5: the source file's checksum as the run folder records it (summary.json started_from); "
                       "a file that differs is refused").optional();
  Factory<Inserter>::add(catalog, "insertion", std::move(s),
                         [](const Params& p, BuildContext& c) { return std::make_unique<FileInsertion>(p, c); });
}

}  // namespace dpm
