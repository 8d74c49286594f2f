#include "engine/run_summary.hpp"

#include <sys/resource.h>
#include <unistd.h>

#include <fstream>

#include <nlohmann/json.hpp>

#include "engine/build_run.hpp"
#include "io/atomic_file.hpp"
#include "io/binary_stream.hpp"

namespace dpm {

using nlohmann::json;

double residentMemoryBytes() {
  std::ifstream statm("/proc/self/statm");
  double pages = 0, resident = 0;
  if (!(statm >> pages >> resident)) return 0;
  return resident * static_cast<double>(::sysconf(_SC_PAGESIZE));
}

RunHistory RunHistory::fromJson(const std::string& text) {
  RunHistory h;
  if (text.empty()) return h;
  try {
    const json record = json::parse(text);  // named: a temporary would die before the loop body
    for (const auto& s : record.at("segments"))
      h.segments_.push_back({s.at("began").get<std::string>(), s.at("start_time").get<double>(),
                             s.at("end_time").get<double>(), s.at("start_step").get<long>(),
                             s.at("end_step").get<long>(), s.at("wall_seconds").get<double>(),
                             s.at("ended").get<std::string>(), s.value("off_schedule_checkpoint", false),
                             s.value("particle_steps", 0.0), s.value("peak_particles", std::size_t{0}),
                             s.contains("particle_steps")});
  } catch (const json::exception& e) {
    throw FormatError(std::string("the run record in the checkpoint cannot be read: ") + e.what());
  }
  return h;
}

std::string RunHistory::toJson() const {
  json segments = json::array();
  for (const auto& s : segments_) {
    json segment = {{"began", s.began},        {"start_time", s.startTime},     {"end_time", s.endTime},
                    {"start_step", s.startStep}, {"end_step", s.endStep},       {"wall_seconds", s.wallSeconds},
                    {"ended", s.ended},          {"particle_steps", s.particleSteps},
                    {"peak_particles", s.peakParticles}};
    if (s.offSchedule) segment["off_schedule_checkpoint"] = true;  // only then: older records lack it
    segments.push_back(std::move(segment));
  }
  return json{{"segments", segments}}.dump();
}

void RunHistory::beginSegment(double time, long step, const std::string& how, std::size_t particles) {
  segments_.push_back({how, time, time, step, step, 0, "", false, 0, particles, true});
}

void RunHistory::endSegment(double time, long step, double wallSeconds, const std::string& why, bool offSchedule) {
  if (segments_.empty()) return;
  auto& s = segments_.back();
  s.endTime = time;
  s.endStep = step;
  s.wallSeconds = wallSeconds;
  s.ended = why;
  s.offSchedule = offSchedule;
}

void RunHistory::reopenSegment() {
  if (segments_.empty()) return;
  segments_.back().ended.clear();
  segments_.back().offSchedule = false;
}

double RunHistory::totalParticleSteps(std::size_t particlesNow) const {
  double total = 0;
  for (const auto& s : segments_)
    total += s.particleStepsKnown ? s.particleSteps
                                  : static_cast<double>(s.endStep - s.startStep) * static_cast<double>(particlesNow);
  return total;
}

double RunHistory::totalWallSeconds() const {
  double total = 0;
  for (const auto& s : segments_) total += s.wallSeconds;
  return total;
}

std::filesystem::path writeRunSummary(const std::filesystem::path& folder, const RunPlan& plan,
                                      const RunHistory& history, const std::string& status, double baselineMemoryBytes,
                                      const std::vector<std::string>& files, const std::vector<std::string>& overrides) {
  const Simulation& sim = *plan.simulation;
  const EnergyBalance e = sim.energyBalance();
  long steps = 0;
  for (const auto& s : history.segments()) steps += s.endStep - s.startStep;
  const double wall = history.totalWallSeconds();
  const double particleSteps = history.totalParticleSteps(sim.particles().owned());
  // Memory is this process's (peak resident size), so it is set against the most particles this process
  // held: after a restart, those of the last segment.
  const std::size_t peakParticles = history.segments().empty() ? sim.particles().owned()
                                                                : history.segments().back().peakParticles;
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  const double peakBytes = 1024.0 * static_cast<double>(usage.ru_maxrss);  // Linux reports kB
  json summary = {
      {"dpmapp", std::string(DPM_VERSION) + " (git " + DPM_GIT_REVISION + ")"},
      {"name", plan.name},
      {"status", status},
      {"time", {{"reached", sim.time()}, {"end_time", sim.settings().endTime}, {"steps", sim.steps()},
                {"time_step", sim.settings().timeStep}}},
      {"particles", {{"now", sim.particles().owned()}, {"inserted_during_run", sim.inserted()},
                     {"removed_during_run", sim.removed()}, {"left_domain", sim.leftDomain()},
                     {"outside_domain_now", sim.outsideDomainNow()}, {"contacts", sim.contactCount()}}},
      {"energy_J",
       {{"at_start", e.start}, {"now", e.now}, {"kinetic_now", sim.kineticEnergy()},
        {"potential_now", sim.potentialEnergy()}, {"work_by_walls", e.wallWork},
        {"work_by_held_particles", e.heldWork}, {"brought_by_insertion", e.inserted},
        {"carried_out_by_removal", e.removed}, {"periodic_wrapping", e.wrapped}, {"gravity_switch", e.gravitySwitch},
        {"dissipated_or_stored_in_contacts", e.dissipated()}}},
      {"cost", {{"wall_seconds", wall}, {"steps_timed", steps}, {"particle_steps", particleSteps},
                {"particle_steps_per_second", wall > 0 ? particleSteps / wall : 0.0},
                {"peak_memory_bytes", peakBytes}, {"memory_before_case_bytes", baselineMemoryBytes},
                {"peak_particles_of_this_process", peakParticles},
                {"run_memory_bytes_per_particle",
                 peakParticles > 0 ? (peakBytes - baselineMemoryBytes) / static_cast<double>(peakParticles) : 0.0},
                {"neighbour_list",  // to judge simulation.neighbour_skin by: rebuilds are a pass over every pair
                 {{"skin_m", sim.settings().skin}, {"rebuilds", sim.listRebuilds()},
                  {"steps_per_rebuild", sim.listRebuilds() > 0 ? static_cast<double>(sim.steps()) /
                                                                     static_cast<double>(sim.listRebuilds())
                                                               : 0.0},
                  {"listed_pairs_now", sim.listedPairs()}}}}},
      {"segments", json::parse(history.toJson())["segments"]},
      {"case_overrides", overrides}};
  summary["files"] = files;
  summary["files"].push_back("summary.json");
  if (!plan.startedFrom.empty()) {  // the other runs' files the scene was read from (docs/protocol.md)
    json sources = json::array();
    for (const auto& source : plan.startedFrom)
      sources.push_back({{"path", source.file.string()}, {"snapshot", source.snapshot},
                         {"snapshots_in_file", source.snapshots}, {"snapshot_time", source.snapshotTime},
                         {"final_time", source.finalTime}, {"checksum", source.checksum},
                         {"particles", source.particles}});
    summary["started_from"] = sources;
  }
  if (const Protocol* protocol = sim.protocol()) {  // what the events and controllers did (docs/protocol.md)
    json events = json::array(), controllers = json::array();
    for (const auto& e : protocol->events()) events.push_back({{"name", e.name}, {"fired", e.fired}});
    for (const auto& c : protocol->controllers())
      controllers.push_back({{"name", c.name}, {"output", c.output}, {"last_error", c.lastError}});
    summary["events"] = events;
    summary["controllers"] = controllers;
  }
  if (sim.settings().energyAudit) {  // asked for by an energy_balance output
    const ContactEnergyLedger& c = sim.contactEnergy();
    summary["energy_J"]["contact_audit"] = {
        {"stored_at_start", c.storedAtStart},
        {"stored_now", {{"normal", c.normal}, {"adhesion", c.adhesion}, {"tangential", c.tangential},
                        {"rolling", c.rolling}, {"torsion", c.torsion}}},
        {"dissipated", {{"normal", c.dissipatedNormal}, {"tangential", c.dissipatedTangential},
                        {"rolling", c.dissipatedRolling}, {"torsion", c.dissipatedTorsion}}},
        {"balance_error", auditedBalanceError(e, c)}};
  }
  const auto target = folder / "summary.json";
  writeFileAtomically(target, summary.dump(2) + "\n");
  return target;
}

}  // namespace dpm
