// Insertion 'from_file'. The table: a header row naming the columns (in any order; a cell may carry its SI unit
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
#include "core/text.hpp"
#include "engine/build_context.hpp"
#include "insertion/file_insertion.hpp"
#include "insertion/inserter.hpp"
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

class FileInsertion final : public Inserter {
 public:
  FileInsertion(const Params& p, BuildContext& context) : where_(p.whereOf("file")) {
    const std::string name = p.string("file");
    const std::filesystem::path path =
        std::filesystem::path(name).is_absolute() ? std::filesystem::path(name) : context.caseFolder / name;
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
      if (!context.domain.contains(r.x))
        fail("the particle's centre " + formatVector(r.x) +
             " m lies outside the domain; enlarge 'simulation.domain' or give a 'shift'");
      rows_.push_back(r);
    }
    if (column.empty()) throw CaseError(where_, "the particle table '" + name + "' is empty");
    if (rows_.empty()) throw CaseError(where_, "the particle table '" + name + "' has a header but no particles");
  }

  PlannedParticles planned() const override { return {static_cast<double>(rows_.size()), where_, "rows of the table"}; }
  void insert(ParticleStore& particles, BuildContext& context) override {
    for (const Row& r : rows_) {
      const auto i = particles.addOwned(r.x, r.v, r.radius, context.species[r.species].density, r.species);
      particles.angularVelocity[i] = r.w;
    }
  }

 private:
  std::vector<Row> rows_;
  SourceLocation where_;
};

}  // namespace

void registerFileInsertion(Catalog& catalog) {
  Spec s("from_file", "particles read from a CSV table (header x, y, z, radius; optional vx, vy, vz, wx, wy, wz, "
                      "species; units as dpmapp writes them, e.g. 'x [m]', SI only): a packing prepared once and reused");
  s.string("file", "the table, relative to the case file's folder");
  s.reference("species", "species", "species of every particle when the table has no 'species' column").optional();
  s.vector("shift", Dimension::Length(), "a translation added to every position").byDefault("0 0 0");
  Factory<Inserter>::add(catalog, "insertion", std::move(s),
                         [](const Params& p, BuildContext& c) { return std::make_unique<FileInsertion>(p, c); });
}

}  // namespace dpm
