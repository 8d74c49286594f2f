// Outputs 'particle_trace' and 'energy_series': CSV time series for checks and plots. The trace records
// the full state of the first few particles (validation cases have one or two); the energy series records
// global quantities of every particle. Rows are flushed as they are written, so a stopped run keeps them;
// a restart cuts the file back to its length at the checkpoint and appends from there. Every header cell is
// `name [unit]` with the SI unit ("1" for counts, ids and steps), as the HDF5 datasets' unit attributes spell
// them: the file says what its numbers are (docs/output-layout.md, "CSV").
#include <fstream>
#include <iomanip>

#include "core/diagnostics.hpp"
#include "engine/build_context.hpp"
#include "engine/simulation.hpp"
#include "io/binary_stream.hpp"
#include "io/output.hpp"
#include "io/snapshot_schedule.hpp"
#include "params/common_specs.hpp"
#include "registry/factory.hpp"

namespace dpm {
namespace {

constexpr std::uint32_t kStateVersion = 1;
// A checkpointed CSV longer than this is damage, not data (a row is ~200 bytes; 2^40 bytes is 5e9 rows).
constexpr std::uint64_t kMaxCsvBytes = std::uint64_t{1} << 40;

// One column of a CSV series: its name and its SI unit.
struct CsvColumn {
  std::string name, unit;
};

// "step [1],time [s],...": pandas keeps the cells as column names, numpy's genfromtxt(names=True) turns them
// into step_1, time_s; python/dpmapp reads name and unit apart.
std::string headerLine(const std::vector<CsvColumn>& columns) {
  std::string line;
  for (const auto& c : columns) line += (line.empty() ? "" : ",") + c.name + " [" + c.unit + "]";
  return line;
}

class CsvOutput : public Output {
 public:
  CsvOutput(const Params& p, std::string type)
      : type_(std::move(type)), schedule_(p, {.everySteps = 1}), file_(p.string("file")) {}

  std::vector<std::string> fileNames() const override { return {file_}; }
  void open(const std::filesystem::path& folder) override {
    path_ = folder / file_;
    out_.open(path_, std::ios::trunc);
    if (!out_) throw RunError("cannot write '" + path_.string() + "'");
    out_ << std::setprecision(17) << headerLine(columns()) << "\n";
    flush();
  }
  bool due(const Simulation& s) override { return schedule_.due(s); }
  void write(const Simulation& s) override {
    if (!schedule_.claim(s.steps())) return;
    rows(s, out_);
    flush();
  }
  std::vector<std::filesystem::path> close(const Simulation&) override {
    out_.close();
    return {path_};
  }

  void saveState(BinaryWriter& out) const override {
    BinaryWriter state;
    state.put<std::uint32_t>(kStateVersion);
    schedule_.saveState(state);
    state.put<std::uint64_t>(length_);
    out.putSection(type_, state);
  }
  void resume(const std::filesystem::path& folder, BinaryReader& in) override {
    BinaryReader state = in.section(type_);
    state.expectVersion(kStateVersion, type_);
    schedule_.resume(state);
    const auto length = state.getCount(kMaxCsvBytes, "bytes of CSV");
    state.expectEnd();

    path_ = folder / file_;
    std::error_code ec;
    const auto size = std::filesystem::file_size(path_, ec);
    if (ec) throw RunError("cannot continue '" + path_.string() + "': " + ec.message());
    if (size < length)
      throw RunError("cannot continue '" + path_.string() + "': it has " + std::to_string(size) +
                     " bytes, fewer than the " + std::to_string(length) + " it had at the checkpoint");
    // Rows written after the checkpoint by the run that stopped are dropped; the restart writes them again.
    std::filesystem::resize_file(path_, length, ec);
    if (ec) throw RunError("cannot cut '" + path_.string() + "' back to its checkpoint length: " + ec.message());
    out_.open(path_, std::ios::app);
    if (!out_) throw RunError("cannot append to '" + path_.string() + "'");
    out_ << std::setprecision(17);
    length_ = length;
  }

 protected:
  virtual std::vector<CsvColumn> columns() const = 0;
  virtual void rows(const Simulation& s, std::ostream& out) const = 0;

 private:
  void flush() {
    out_.flush();
    if (!out_) throw RunError("cannot write '" + path_.string() + "' (disk full?)");
    // The file's size, not tellp(): in append mode (after a restart) the stream's position says nothing.
    std::error_code ec;
    length_ = std::filesystem::file_size(path_, ec);
    if (ec) throw RunError("cannot write '" + path_.string() + "': " + ec.message());
  }

  std::string type_;  // names the checkpoint section
  SnapshotSchedule schedule_;
  std::string file_;
  std::filesystem::path path_;
  std::ofstream out_;
  std::uint64_t length_ = 0;  // bytes in the file after the last complete row
};

class ParticleTrace final : public CsvOutput {
 public:
  ParticleTrace(const Params& p)
      : CsvOutput(p, "particle_trace"), count_(static_cast<std::size_t>(p.integer("max_particles"))) {}

 private:
  std::vector<CsvColumn> columns() const override {
    return {{"step", "1"},   {"time", "s"},     {"id", "1"},       {"x", "m"},       {"y", "m"},       {"z", "m"},
            {"vx", "m/s"},   {"vy", "m/s"},     {"vz", "m/s"},     {"wx", "rad/s"},  {"wy", "rad/s"},  {"wz", "rad/s"},
            {"fx", "N"},     {"fy", "N"},       {"fz", "N"},       {"tx", "N m"},    {"ty", "N m"},    {"tz", "N m"},
            {"radius", "m"}};
  }
  void rows(const Simulation& s, std::ostream& out) const override {
    const auto& p = s.particles();
    for (std::size_t i = 0; i < p.owned() && i < count_; ++i) {
      out << s.steps() << ',' << s.time() << ',' << p.id[i];
      for (const Vec3* v : {&p.position[i], &p.velocity[i], &p.angularVelocity[i], &p.force[i], &p.torque[i]})
        out << ',' << v->x() << ',' << v->y() << ',' << v->z();
      out << ',' << p.radius[i] << '\n';
    }
  }
  std::size_t count_;
};

class EnergySeries final : public CsvOutput {
 public:
  EnergySeries(const Params& p) : CsvOutput(p, "energy_series") {}

 private:
  std::vector<CsvColumn> columns() const override {
    return {{"step", "1"},     {"time", "s"},      {"translational_energy", "J"}, {"rotational_energy", "J"},
            {"contacts", "1"}, {"particles", "1"}, {"candidate_pairs", "1"}};
  }
  void rows(const Simulation& s, std::ostream& out) const override {
    out << s.steps() << ',' << s.time() << ',' << s.translationalEnergy() << ',' << s.rotationalEnergy() << ','
        << s.contactCount() << ',' << s.particles().owned() << ',' << s.candidatePairs() << '\n';
  }
};

// The energy balance from the contacts' audit (contact_energy.hpp): every column in J, and the balance
// error = (kinetic + potential + stored + dissipated) now - (at start + wall work + inserted - removed + wrapped),
// which integration alone makes nonzero: O(dt) relative to the energy that flowed (docs/energy-balance.md).
class EnergyBalanceSeries final : public CsvOutput {
 public:
  EnergyBalanceSeries(const Params& p) : CsvOutput(p, "energy_balance") {}

 private:
  std::vector<CsvColumn> columns() const override {
    std::vector<CsvColumn> c = {{"step", "1"}, {"time", "s"}};
    for (const char* energy : {"kinetic", "potential", "stored_normal", "stored_adhesion", "stored_tangential",
                               "stored_rolling", "stored_torsion", "dissipated_normal", "dissipated_tangential",
                               "dissipated_rolling", "dissipated_torsion", "work_by_walls", "work_by_held_particles",
                               "inserted", "removed", "periodic_wrapping", "gravity_switch", "at_start", "balance_error"})
      c.push_back({energy, "J"});
    return c;
  }
  void rows(const Simulation& s, std::ostream& out) const override {
    const EnergyBalance e = s.energyBalance();
    const ContactEnergyLedger& c = s.contactEnergy();
    out << s.steps() << ',' << s.time();
    for (double v : {s.kineticEnergy(), s.potentialEnergy(), c.normal, c.adhesion, c.tangential, c.rolling, c.torsion,
                     c.dissipatedNormal, c.dissipatedTangential, c.dissipatedRolling, c.dissipatedTorsion, e.wallWork,
                     e.heldWork, e.inserted, e.removed, e.wrapped, e.gravitySwitch, e.start + c.storedAtStart,
                     auditedBalanceError(e, c)})
      out << ',' << v;
    out << '\n';
  }
};

// The case's measurements (protocol/measurement.hpp), one column each, in the order they are declared.
class MeasurementSeries final : public CsvOutput {
 public:
  MeasurementSeries(const Params& p, std::vector<CsvColumn> measured)
      : CsvOutput(p, "measurement_series"), measured_(std::move(measured)) {}

 private:
  std::vector<CsvColumn> columns() const override {
    std::vector<CsvColumn> c = {{"step", "1"}, {"time", "s"}};
    c.insert(c.end(), measured_.begin(), measured_.end());
    return c;
  }
  void rows(const Simulation& s, std::ostream& out) const override {
    out << s.steps() << ',' << s.time();
    for (const auto& m : s.protocol()->measurements()) out << ',' << m->value(s);
    out << '\n';
  }
  std::vector<CsvColumn> measured_;
};

void commonKeys(Spec& s, const std::string& file) {
  declareScheduleKeys(s, "rows", "a row every step");
  s.string("file", "file name inside the run folder").byDefault(file);
}

template <class Csv>
void add(Catalog& catalog, Spec s) {
  Factory<Output>::add(catalog, "output", std::move(s), [](const Params& p, BuildContext&) {
    requirePlainFileName(p, "file");
    requireOneSchedule(p);
    return std::make_unique<Csv>(p);
  });
}

}  // namespace

void registerCsvOutputs(Catalog& catalog) {
  {
    Spec s("particle_trace", "CSV time series of the full state of the first particles (by creation order)");
    commonKeys(s, "trace.csv");
    s.integer("max_particles", "how many particles to record").byDefault("10").in(Range::atLeast(1));
    add<ParticleTrace>(catalog, std::move(s));
  }
  {
    Spec s("energy_series",
           "CSV time series of the kinetic energies, contacts, particles and the neighbour search's candidate pairs so far");
    commonKeys(s, "energy.csv");
    add<EnergySeries>(catalog, std::move(s));
  }
  {
    Spec s("energy_balance",
           "CSV time series of the energy balance: kinetic, potential, the energy stored and dissipated in the contacts "
           "by mechanism (normal, adhesion, tangential, rolling, torsion), the work of moving walls, the energy inserted, "
           "removed and wrapped, and the balance error. Declaring it turns on the contacts' energy audit, which runs "
           "the general contact kernel (slower than a compiled one: for checks, not production runs)");
    commonKeys(s, "energy_balance.csv");
    add<EnergyBalanceSeries>(catalog, std::move(s));
  }
  {
    Spec s("measurement_series", "CSV time series of the case's measurements (one column each, by name, in SI units)");
    commonKeys(s, "measurements.csv");
    Factory<Output>::add(catalog, "output", std::move(s), [](const Params& p, BuildContext& c) {
      requirePlainFileName(p, "file");
      requireOneSchedule(p);
      if (c.measurementColumns.empty())
        throw CaseError(p.where, "a measurement_series needs measurements: declare them under 'measurements'");
      std::vector<CsvColumn> columns;
      for (const auto& [name, unit] : c.measurementColumns) columns.push_back({name, unit});
      return std::make_unique<MeasurementSeries>(p, std::move(columns));
    });
  }
}

}  // namespace dpm
