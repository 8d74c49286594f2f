// dpmapp run / resume / inspect: a run in its own folder, continued from checkpoints after a stop.
#include <fmt/core.h>
#include <unistd.h>

#include <csignal>
#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "case/case_spec.hpp"
#include "case/load_case.hpp"
#include "commands.hpp"
#include "core/diagnostics.hpp"
#include "cg/cg_from_snapshots.hpp"
#include "engine/build_run.hpp"
#include "engine/checkpoint.hpp"
#include "engine/run_loop.hpp"
#include "engine/run_summary.hpp"
#include "io/atomic_file.hpp"
#include "io/binary_stream.hpp"
#include "io/run_folder_lock.hpp"
#include "params/effective_case.hpp"
#include "registry/catalog.hpp"

namespace dpm::app {
namespace fs = std::filesystem;

namespace {

volatile std::sig_atomic_t gStopRequest = 0;

// The first SIGINT/SIGTERM asks the run to stop after this step with a checkpoint; a second one stops
// at once (the default action), for a user who does not want to wait.
extern "C" void onStopSignal(int signal) {
  if (gStopRequest != 0) {
    std::signal(signal, SIG_DFL);
    std::raise(signal);
    return;
  }
  gStopRequest = signal;
}

void installStopHandlers() {
  struct sigaction action {};
  action.sa_handler = onStopSignal;
  sigemptyset(&action.sa_mask);
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
}

// The case as understood (every default written out), with the command-line overrides it includes and the
// files of other runs its scene was read from (summary.json 'started_from' has the same, docs/protocol.md).
std::string effectiveCase(const LoadedCase& loaded, const CaseSource& source, const RunPlan& plan) {
  std::string header;
  for (const auto& o : source.overrides) header += "# with --set " + o + "\n";
  for (const auto& from : plan.startedFrom)
    header += fmt::format("# started from {} (snapshot {} of {}, t = {} s; the source ended at t = {} s; {})\n",
                          from.file.string(), from.snapshot, from.snapshots, from.snapshotTime, from.finalTime,
                          from.checksum);
  return header + effectiveCaseYaml(loaded.tree, caseSpec(), catalog(), source.path);
}

// What every run writes into its folder before the first step: the case as given and as understood.
void recordCase(const fs::path& folder, const LoadedCase& loaded, const CaseSource& source, const RunPlan& plan) {
  writeFileAtomically(folder / ("case." + source.format), source.text);
  writeFileAtomically(folder / "run.yaml", effectiveCase(loaded, source, plan));
}

// A restart may change the case (a later end_time, other outputs). The folder keeps the case the run started
// with as case.<format>; each restart's case that differs from it goes to case_history/, named by the step it
// continued from (with a header naming its --set overrides), and run.yaml is the effective case of the latest
// segment.
void recordRestartCase(const fs::path& folder, const LoadedCase& loaded, const CaseSource& source,
                       const CheckpointContents& from, const RunPlan& plan) {
  const fs::path original = folder / ("case." + source.format);
  if (!fs::exists(original)) {
    writeFileAtomically(original, source.text);
  } else if (CaseSource::read(original.string()).text != source.text || from.caseOverrides != source.overrides) {
    std::string header;
    for (const auto& o : source.overrides) header += (source.format == "xml" ? "<!-- with --set " + o + " -->\n" : "# with --set " + o + "\n");
    fs::create_directories(folder / "case_history");
    writeFileAtomically(folder / "case_history" / fmt::format("case_restart_{:012d}.{}", from.step, source.format),
                        header + source.text);
  }
  writeFileAtomically(folder / "run.yaml", effectiveCase(loaded, source, plan));
}

// The run folder's lock, or a message naming who holds it (and nothing).
std::optional<RunFolderLock> lockRunFolder(const fs::path& folder) {
  std::string holder;
  auto lock = RunFolderLock::tryAcquire(folder, holder);
  if (!lock)
    fmt::print(stderr,
               "error: the run folder '{}' is in use by {}; one run per folder at a time: wait for it to end, or stop "
               "it (SIGINT or SIGTERM write a checkpoint) and then 'dpmapp resume {}'\n",
               folder.string(), holder, folder.string());
  return lock;
}

// Empties a run folder for --overwrite, all but the lock this process holds on it.
void removeContentsExceptLock(const fs::path& folder) {
  for (const auto& entry : fs::directory_iterator(folder))
    if (entry.path().filename() != RunFolderLock::kFileName) fs::remove_all(entry.path());
}

// The session's part of the run options: the stop, the progress reports, the baseline memory.
RunOptions sessionRunOptions(const SessionOptions& session, double baselineMemoryBytes) {
  RunOptions options;
  options.maxSteps = session.maxSteps;
  options.progress.live = session.forceProgress || ::isatty(STDERR_FILENO);
  options.progress.logEverySeconds = ::isatty(STDOUT_FILENO) ? 0 : session.progressLogSeconds;
  options.baselineMemoryBytes = baselineMemoryBytes;
  return options;
}

// Particles that left the domain: deleted (outside_domain: delete) or still out there (warn).
void reportDomainExits(const Simulation& sim) {
  if (sim.leftDomain() > 0)
    fmt::print("note: {} particles left the domain and were deleted (simulation.outside_domain: delete; summary.json "
               "particles.left_domain)\n",
               sim.leftDomain());
  if (const std::size_t outside = sim.outsideDomainNow(); outside > 0)
    fmt::print("warning: {} particles are outside the domain (simulation.outside_domain: warn)\n", outside);
}

int execute(RunPlan& plan, const fs::path& folder, RunOptions& options, const std::string& what) {
  fmt::print("dpmapp: {} '{}' in {}\n", what, plan.name, fs::absolute(folder).string());
  for (const auto& note : plan.notes) fmt::print("  {}\n", note);
  gStopRequest = 0;
  options.stopRequest = &gStopRequest;
  installStopHandlers();
  const RunReport report = runToEnd(plan, folder, options);
  if (report.stoppedBySignal) {
    fmt::print(stderr, "stopped by signal {} at t = {:.6g} s (step {}); checkpoint {}\ncontinue with: dpmapp resume {}\n",
               report.stoppedBySignal, plan.simulation->time(), report.steps, report.lastCheckpoint.string(),
               folder.string());
    return 128 + report.stoppedBySignal;
  }
  if (report.stoppedAtStepLimit) {  // planned: success, and the run can go on
    fmt::print("stopped at step {} (--steps {}) before end_time {:.6g} s: t = {:.6g} s, {} particles, wall time "
               "{:.3g} s ({:.3g} particle-steps/s)\n",
               report.steps, options.maxSteps, plan.simulation->settings().endTime, plan.simulation->time(),
               report.particles, report.wallSeconds, report.particleStepsPerSecond);
    if (!plan.checkpoints.enabled) {
      fmt::print("this run cannot be resumed: the case disables checkpoints (checkpoint: {{enabled: false}})\n");
    } else {
      if (!report.lastCheckpoint.empty()) fmt::print("checkpoint {}\n", report.lastCheckpoint.string());
      fmt::print("continue with: dpmapp resume {}\n", folder.string());
    }
    return kOk;
  }
  fmt::print("done: {} steps, {} particles, t = {:.6g} s, wall time {:.3g} s ({:.3g} particle-steps/s)\n",
             report.steps, report.particles, plan.simulation->time(), report.wallSeconds,
             report.particleStepsPerSecond);
  reportDomainExits(*plan.simulation);
  fmt::print("outputs in {}:\n", fs::absolute(folder).string());
  for (const auto& f : report.files) fmt::print("  {}\n", f.string());
  return kOk;
}

// Runs `body`, turning every failure into a message and an exit code, never a crash.
template <class Body>
int guarded(Body&& body) {
  try {
    return body();
  } catch (const CaseError& e) {
    return reportCaseError(e);
  } catch (const FormatError& e) {
    fmt::print(stderr, "error: cannot restart: {}\n", e.what());
    return kInvalidCase;
  } catch (const RunError& e) {
    fmt::print(stderr, "error: the run failed: {}\n", e.what());
    return kRunFailed;
  } catch (const std::exception& e) {  // file system and anything unforeseen
    fmt::print(stderr, "error: {}\n", e.what());
    return kRunFailed;
  }
}

int restart(const RunArguments& args, double baselineMemoryBytes) {
  const CheckpointContents checkpoint = readCheckpointFile(args.restartFrom);
  const fs::path folder = runFolderOf(args.restartFrom);
  if (!args.outputFolder.empty() && fs::absolute(args.outputFolder).lexically_normal() != folder) {
    fmt::print(stderr, "error: a restart continues in the run folder of its checkpoint ({}); leave out --output\n",
               folder.string());
    return kUsage;
  }
  const auto lock = lockRunFolder(folder);
  if (!lock) return kUsage;
  const LoadedCase loaded = loadCase(args.casePath, args.overrides);
  checkRestartCompatible(loaded, checkpoint);
  RunPlan plan = buildRun(loaded, args.session.limits);
  RunOptions options = sessionRunOptions(args.session, baselineMemoryBytes);
  options.restart = &checkpoint;
  options.source = CaseSource::read(args.casePath);
  options.source.overrides = args.overrides;
  recordRestartCase(folder, loaded, options.source, checkpoint, plan);
  return execute(plan, folder, options,
                 fmt::format("continuing from t = {:.6g} s (step {}) of", checkpoint.time, checkpoint.step));
}

}  // namespace

int runCommand(const RunArguments& args) {
  return guarded([&] {
    const double baseline = residentMemoryBytes();
    if (!args.restartFrom.empty()) return restart(args, baseline);
    const LoadedCase loaded = loadCase(args.casePath, args.overrides);
    RunPlan plan = buildRun(loaded, args.session.limits);
    const fs::path folder = args.outputFolder.empty() ? fs::path(plan.name + "_output") : fs::path(args.outputFolder);
    const bool replace = fs::exists(folder) && !fs::is_empty(folder);
    if (replace) {
      if (!args.overwrite) {
        fmt::print(stderr, "error: the output folder '{}' exists and is not empty; use --overwrite to replace it, "
                           "--output to choose another, or 'dpmapp resume {}' to continue its run\n",
                   folder.string(), folder.string());
        return kUsage;
      }
    }
    fs::create_directories(folder);
    const auto lock = lockRunFolder(folder);  // before anything is replaced: the folder may be running
    if (!lock) return kUsage;
    if (replace) removeContentsExceptLock(folder);
    RunOptions options = sessionRunOptions(args.session, baseline);
    options.source = CaseSource::read(args.casePath);
    options.source.overrides = args.overrides;
    recordCase(folder, loaded, options.source, plan);
    return execute(plan, folder, options, "running");
  });
}

int cgCommand(const CgArguments& args) {
  return guarded([&] {
    const LoadedCase loaded = loadCase(args.casePath, {});
    RunPlan plan = buildRun(loaded);
    const fs::path from(args.fromFolder);
    fs::path snapshots(args.snapshots);
    if (snapshots.empty()) {
      for (const auto& o : loaded.params.list("outputs"))
        if (o.type == "hdf5") {
          snapshots = from / o.string("file");
          break;
        }
      if (snapshots.empty()) {
        fmt::print(stderr, "error: the case has no hdf5 output, so its snapshots' file is unknown: name it with --snapshots\n");
        return kUsage;
      }
    }
    if (!fs::exists(snapshots)) {
      fmt::print(stderr, "error: there is no snapshot file '{}' (the case's hdf5 output in the run folder '{}')\n",
                 snapshots.string(), from.string());
      return kUsage;
    }
    const fs::path folder = args.outputFolder.empty() ? from / "cg_from_snapshots" : fs::path(args.outputFolder);
    // Replacing the output folder must never remove the run: refuse a folder that is the run's or holds it.
    const fs::path relative = fs::weakly_canonical(from).lexically_relative(fs::weakly_canonical(folder));
    if (!relative.empty() && *relative.begin() != "..") {
      fmt::print(stderr, "error: the output folder '{}' would hold the run folder '{}'; choose a folder inside it or "
                         "elsewhere\n", folder.string(), from.string());
      return kUsage;
    }
    if (fs::exists(folder) && !fs::is_empty(folder)) {
      if (!args.overwrite) {
        fmt::print(stderr, "error: the output folder '{}' exists and is not empty; use --overwrite to replace it or "
                           "--output to choose another\n", folder.string());
        return kUsage;
      }
      fs::remove_all(folder);
    }
    fs::create_directories(folder);
    const CgFromSnapshotsReport report = runCgOnSnapshots(plan, snapshots, folder);
    fmt::print("coarse-grained {} snapshots of {} ({} stage{})\n", report.snapshots, snapshots.string(), report.stages,
               report.stages == 1 ? "" : "s");
    for (const auto& t : report.perStage)
      fmt::print("  stage '{}': {} samples, {} frame{}; sums {:.3f} s, reading {:.3f} s, writing {:.3f} s\n", t.file,
                 t.samples, t.frames, t.frames == 1 ? "" : "s", t.sumSeconds, t.readSeconds, t.writeSeconds);
    fmt::print("outputs in {}:\n", fs::absolute(folder).string());
    for (const auto& f : report.files) fmt::print("  {}\n", f.filename().string());
    return kOk;
  });
}

int resumeCommand(const std::string& folderName, const SessionOptions& session) {
  return guarded([&] {
    const double baseline = residentMemoryBytes();
    const fs::path folder = fs::absolute(folderName).lexically_normal();
    const auto lock = lockRunFolder(folder);
    if (!lock) return kUsage;
    const auto candidates = listCheckpoints(folder);
    if (candidates.empty()) {
      fmt::print(stderr, "error: no checkpoint in '{}' (looked for checkpoints/checkpoint_*.dpmckpt)\n",
                 checkpointFolder(folder).string());
      return kUsage;
    }
    // The newest checkpoint that reads; a damaged one is reported and skipped for the one before it.
    std::optional<CheckpointContents> checkpoint;
    for (const auto& file : candidates) {
      try {
        checkpoint = readCheckpointFile(file);
        break;
      } catch (const FormatError& e) {
        fmt::print(stderr, "warning: skipping {}\n", e.what());
      }
    }
    if (!checkpoint) {
      fmt::print(stderr, "error: none of the {} checkpoints in '{}' can be read\n", candidates.size(),
                 checkpointFolder(folder).string());
      return kInvalidCase;
    }
    const RunHistory record = RunHistory::fromJson(checkpoint->runRecord);
    if (!record.segments().empty() && record.segments().back().ended == "end") {
      fmt::print("dpmapp: the run in {} is complete (t = {:.6g} s, step {}): nothing to resume; to run it longer, "
                 "'dpmapp run CASE --restart {}' with a later end_time\n",
                 folder.string(), checkpoint->time, checkpoint->step, candidates.front().string());
      return kOk;
    }
    const LoadedCase loaded = loadCaseText(checkpoint->caseText, checkpoint->casePath,
                                           checkpoint->caseFormat == "xml" ? CaseFormat::Xml : CaseFormat::Yaml,
                                           checkpoint->caseOverrides);
    RunPlan plan = buildRun(loaded, session.limits);
    RunOptions options = sessionRunOptions(session, baseline);
    options.restart = &*checkpoint;
    options.source = {checkpoint->casePath, checkpoint->caseFormat, checkpoint->caseText, checkpoint->caseOverrides};
    return execute(plan, folder, options,
                   fmt::format("resuming from t = {:.6g} s (step {}) of", checkpoint->time, checkpoint->step));
  });
}

int inspectCommand(const std::string& file) {
  return guarded([&] {
    const CheckpointContents c = readCheckpointFile(file);
    // The digest covers every byte of the simulation state: two runs with equal digests are bit-identical.
    const std::uint64_t digest = fnv1a64(c.simulation);
    nlohmann::json outputs = nlohmann::json::array();
    for (const auto& o : c.outputs) outputs.push_back(o.type);
    const nlohmann::json j = {{"file", file},           {"writer", c.writer},
                              {"case", c.casePath},      {"case_overrides", c.caseOverrides}, {"time", c.time},
                              {"step", c.step},          {"state_bytes", c.simulation.size()},
                              {"state_digest", fmt::format("{:016x}", digest)},
                              {"outputs", outputs},      {"run_record", nlohmann::json::parse(c.runRecord, nullptr, false)}};
    fmt::print("{}\n", j.dump(2));
    return kOk;
  });
}

}  // namespace dpm::app
