// libFuzzer target: whole runs. A case text that the reader accepts is built into a simulation and stepped,
// as `dpmapp run` does, but without outputs, checkpoints or stages (nothing is written).
//
// Input: as fuzz_case_reader, one format byte (lowest bit: 1 = YAML, 0 = XML), then the case text.
// loadCaseText reads and validates it; buildRun builds the scene under a memory limit of kMaxMemoryBytes (the
// resource guard refuses, as a CaseError, any case whose insertions need more at 1 KiB per particle); then the
// simulation takes up to kMaxSteps steps, fewer when the work would exceed kMaxWork (see below).
//
// Bounds, so that every input stays far under libFuzzer's -timeout and -rss_limit_mb:
// - memory: at most 8 MiB budgeted by the guard, so at most 8,192 particles before the run (under the
//   sanitizers, placing 65,536 at random took 22 s: the scene size is not what is fuzzed here);
// - work: a step costs about (particles) x (1 + walls) contact searches, 4 to 14 us each under the sanitizers
//   here; the steps stop once the sum over the steps taken would pass kMaxWork (counted before each step, so
//   particles inserted during the run count too). 8,192 particles get 20 steps without walls, 12 with one,
//   6 with 3, none with 24;
// - random placement (before the run): inputs whose count x max_attempts passes kMaxPlacementTrials (or
//   whose rate_box max_attempts passes kMaxRateAttempts) are not built;
// - files: the case's folder is kCaseFolder, which must not exist, so a mesh file named relative to it is
//   never found; an input naming a mesh file by an absolute path is skipped before buildRun (it could read
//   any file of this machine).
// - known hangs (fuzz-findings.md), left out so that a campaign can look for others: the placement bound
//   above also keeps out F2 (an unbounded max_attempts), and a case with run-time insertion and a
//   'delete_box' is stepped only if the guard would also admit it without the delete_box (F1).
// Outputs are built (their keys and file names checked) but never opened; stages are built, never run.
//
// Expected outcomes: a CaseError (refused with messages, by the reader or by buildRun) and a RunError (a
// valid case that fails while stepping: particles overlapping far too much, a non-finite state). Anything
// else is a bug: a crash, a sanitizer report, any other exception (it escapes and aborts), a hang or
// excessive memory.
//
// DPM_FUZZ_VERBOSE=1 build-fuzz/fuzz/fuzz_case_run <file>... prints what each input gave (for triage).
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "case/load_case.hpp"
#include "core/diagnostics.hpp"
#include "engine/build_run.hpp"

namespace {

constexpr double kMaxMemoryBytes = 8.0 * 1024 * 1024;
constexpr int kMaxSteps = 20;
constexpr double kMaxWork = 2e5;  // particle x (1 + walls) per step, summed over the steps
constexpr const char* kCaseFolder = "/nonexistent-dpm-fuzz-case";
constexpr double kMaxPlacementTrials = 2e6;  // random_box: count x max_attempts
constexpr double kMaxRateAttempts = 1000;     // rate_box: max_attempts (its default is 100)

bool namesAbsoluteMeshFile(const dpm::Params& root) {
  for (const auto& w : root.list("walls"))
    if (w.type == "mesh" && w.has("file") && std::filesystem::path(w.string("file")).is_absolute()) return true;
  return false;
}

// Random placement costs up to count x max_attempts trials (rate_box: max_attempts per particle and step, each
// against every particle). Under the sanitizers 8,000 particles near jamming at the default 1000 attempts took
// 8 s; F2 is an unbounded max_attempts.
bool asksManyAttempts(const dpm::Params& root) {
  for (const auto& p : root.list("particles")) {
    if (!p.has("max_attempts")) continue;
    const double attempts = static_cast<double>(p.integer("max_attempts"));
    if (p.type == "random_box" && attempts * static_cast<double>(p.integer("count")) > kMaxPlacementTrials) return true;
    if (p.type == "rate_box" && attempts > kMaxRateAttempts) return true;
  }
  return false;
}

// F1: with a 'delete_box' the guard does not count run-time insertion, and one step may then fill the
// insertion region, with a brute-force search per particle. Stepped only if the guard admits the case
// without its delete_box boundaries (rate x duration within the limit).
bool unboundedRunTimeInsertion(const dpm::LoadedCase& loaded, const dpm::BuildLimits& limits) {
  const dpm::Params& root = loaded.params;
  bool rate = false;
  for (const auto& p : root.list("particles")) rate = rate || p.type == "rate_box";
  dpm::ParamsList kept;
  for (const auto& b : root.list("boundaries"))
    if (b.type != "delete_box") kept.push_back(b);
  if (!rate || kept.size() == root.list("boundaries").size()) return false;
  dpm::LoadedCase without = loaded;
  without.params.set("boundaries", kept, root.whereOf("boundaries"));
  try {
    dpm::buildRun(without, limits);
  } catch (const dpm::CaseError&) {
    return true;
  }
  return false;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const bool verbose = std::getenv("DPM_FUZZ_VERBOSE") != nullptr;
  static const bool folderAbsent = [] {
    std::error_code ec;
    if (std::filesystem::exists(kCaseFolder, ec) || ec) {
      std::fprintf(stderr, "fuzz_case_run: '%s' exists; it must not (mesh files are read relative to it)\n", kCaseFolder);
      std::abort();
    }
    return true;
  }();
  (void)folderAbsent;
  if (size == 0) return 0;
  const dpm::CaseFormat format = (data[0] & 1) ? dpm::CaseFormat::Yaml : dpm::CaseFormat::Xml;
  const std::string text(reinterpret_cast<const char*>(data + 1), size - 1);
  const std::string name = format == dpm::CaseFormat::Yaml ? "fuzz.yaml" : "fuzz.xml";
  try {
    dpm::LoadedCase loaded = dpm::loadCaseText(text, name, format);
    if (namesAbsoluteMeshFile(loaded.params) || asksManyAttempts(loaded.params)) {
      if (verbose) std::fprintf(stderr, "%s: valid; not built (absolute mesh file, or max_attempts)\n", name.c_str());
      return 0;
    }
    loaded.path = std::string(kCaseFolder) + "/" + name;  // buildRun resolves mesh files against its folder
    const dpm::BuildLimits limits{.maxMemoryBytes = kMaxMemoryBytes};
    dpm::RunPlan plan = dpm::buildRun(loaded, limits);
    if (unboundedRunTimeInsertion(loaded, limits)) {
      if (verbose) std::fprintf(stderr, "%s: valid; built, not stepped (run-time insertion beyond the limit)\n", name.c_str());
      return 0;
    }
    dpm::Simulation& sim = *plan.simulation;
    const double dt = sim.settings().timeStep;
    // As the run loop does: record contacts when an output would write them, compute the first forces.
    auto recordIfNeeded = [&](double time, long steps) {
      bool needed = false;
      for (auto& out : plan.outputs) needed = needed || out->needsContacts(time, steps, dt, false);
      sim.recordContacts(needed);
    };
    recordIfNeeded(sim.time(), sim.steps());
    sim.ensureForces();
    double work = 0;
    int steps = 0;
    for (; steps < kMaxSteps && sim.time() < sim.settings().endTime - 0.5 * dt; ++steps) {
      const double cost = static_cast<double>(sim.particles().owned()) * static_cast<double>(1 + sim.walls().size());
      if (work + cost > kMaxWork) break;
      work += cost;
      recordIfNeeded(sim.time() + dt, sim.steps() + 1);
      sim.step();
      for (auto& out : plan.outputs) out->due(sim);  // the triggers, without writing
    }
    sim.checkFinite();
    sim.energyBalance();
    if (verbose)
      std::fprintf(stderr, "%s: valid; %zu particles, %d steps of %g s\n", name.c_str(), sim.particles().owned(), steps, dt);
  } catch (const dpm::CaseError& e) {
    // Expected. Every message must also be printable, as `dpmapp check` prints them.
    for (const auto& d : e.diagnostics().items()) {
      const std::string line = d.str();
      if (verbose) std::fprintf(stderr, "%s\n", line.c_str());
    }
  } catch (const dpm::RunError& e) {
    // Also expected: a valid case that fails while running stops with a message.
    if (verbose) std::fprintf(stderr, "%s: run error: %s\n", name.c_str(), e.what());
  }
  return 0;
}
