// Outputs 'particle_trace' and 'energy_series': CSV time series for checks and plots. The trace records
// the full state of the first few particles (validation cases have one or two); the energy series records
// global quantities of every particle. Rows are flushed as they are written, so a stopped run keeps them.
#include <cstdio>
#include <fstream>
#include <iomanip>

#include "core/diagnostics.hpp"
#include "core/trigger.hpp"
#include "engine/build_context.hpp"
#include "engine/simulation.hpp"
#include "io/output.hpp"
#include "params/common_specs.hpp"
#include "registry/factory.hpp"

namespace dpm {
namespace {

class CsvOutput : public Output {
 public:
  CsvOutput(const Params& p) : every_(p.integer("every_steps")), file_(p.string("file")) {}

  void open(const std::filesystem::path& folder) override {
    path_ = folder / file_;
    out_.open(path_, std::ios::trunc);
    if (!out_) throw RunError("cannot write '" + path_.string() + "'");
    out_ << std::setprecision(17) << header() << "\n";
  }
  bool due(const Simulation& s) override { return s.steps() % every_ == 0; }
  void write(const Simulation& s) override {
    if (s.steps() == lastStep_) return;
    lastStep_ = s.steps();
    rows(s, out_);
    out_.flush();
    if (!out_) throw RunError("cannot write '" + path_.string() + "' (disk full?)");
  }
  std::vector<std::filesystem::path> close(const Simulation& s) override {
    write(s);
    out_.close();
    return {path_};
  }

 protected:
  virtual std::string header() const = 0;
  virtual void rows(const Simulation& s, std::ostream& out) const = 0;

 private:
  long every_;
  std::string file_;
  std::filesystem::path path_;
  std::ofstream out_;
  long lastStep_ = -1;
};

class ParticleTrace final : public CsvOutput {
 public:
  ParticleTrace(const Params& p) : CsvOutput(p), count_(static_cast<std::size_t>(p.integer("max_particles"))) {}

 private:
  std::string header() const override {
    return "step,time,id,x,y,z,vx,vy,vz,wx,wy,wz,fx,fy,fz,tx,ty,tz,radius";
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
  using CsvOutput::CsvOutput;

 private:
  std::string header() const override {
    return "step,time,translational_energy,rotational_energy,contacts,particles,candidate_pairs";
  }
  void rows(const Simulation& s, std::ostream& out) const override {
    out << s.steps() << ',' << s.time() << ',' << s.translationalEnergy() << ',' << s.rotationalEnergy() << ','
        << s.contactCount() << ',' << s.particles().owned() << ',' << s.candidatePairs() << '\n';
  }
};

void commonKeys(Spec& s, const std::string& file) {
  s.integer("every_steps", "steps between rows").byDefault("1").in(Range::atLeast(1));
  s.string("file", "file name inside the run folder").byDefault(file);
}

}  // namespace

void registerCsvOutputs(Catalog& catalog) {
  {
    Spec s("particle_trace", "CSV time series of the full state of the first particles (by creation order)");
    commonKeys(s, "trace.csv");
    s.integer("max_particles", "how many particles to record").byDefault("10").in(Range::atLeast(1));
    Factory<Output>::add(catalog, "output", std::move(s), [](const Params& p, BuildContext&) {
      requirePlainFileName(p, "file");
      return std::make_unique<ParticleTrace>(p);
    });
  }
  {
    Spec s("energy_series",
           "CSV time series of the kinetic energies, contacts, particles and the neighbour search's candidate pairs so far");
    commonKeys(s, "energy.csv");
    Factory<Output>::add(catalog, "output", std::move(s), [](const Params& p, BuildContext&) {
      requirePlainFileName(p, "file");
      return std::make_unique<EnergySeries>(p);
    });
  }
}

}  // namespace dpm
