// dpmapp: runs a declarative DEM case file.  `dpmapp case.yaml` is short for `dpmapp run case.yaml`.
#include <CLI/CLI.hpp>
#include <fmt/core.h>
#include <mpi.h>

#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "commands.hpp"
#include "core/version.hpp"

namespace {

bool looksLikeCaseFile(const std::string& arg) {
  for (const char* ext : {".yaml", ".yml", ".xml"})
    if (arg.size() > std::string(ext).size() && arg.ends_with(ext)) return true;
  return false;
}

int dispatch(int argc, char** argv) {
  using namespace dpm::app;
  std::vector<std::string> args(argv + 1, argv + argc);
  if (!args.empty() && looksLikeCaseFile(args[0])) args.insert(args.begin(), "run");

  CLI::App cli{"dpmapp — discrete particle simulation of granular materials, driven by a case file", "dpmapp"};
  cli.require_subcommand(1);
  cli.set_version_flag("--version", "dpmapp " + dpm::versionText());
  RunArguments run;
  auto* runCmd = cli.add_subcommand("run", "validate a case, run it and write its outputs");
  runCmd->add_option("case", run.casePath, "case file (.yaml or .xml)")->required();
  runCmd->add_option("-o,--output", run.outputFolder, "output folder (default: ./<name>_output)");
  runCmd->add_flag("--overwrite", run.overwrite, "replace an existing output folder");
  runCmd->add_option("--steps", run.session.maxSteps,
                     "stop when the run's step count reaches this, with a checkpoint ('dpmapp resume' goes on)");
  runCmd->add_flag("--progress", run.session.forceProgress, "show progress even when stderr is not a terminal");
  const std::string progressEveryHelp =
      "when stdout is not a terminal (a log file), print a progress line this often, in seconds (default 60; 0: never)";
  runCmd->add_option("--progress-every", run.session.progressLogSeconds, progressEveryHelp)
      ->check(CLI::NonNegativeNumber);
  std::string maxMemory;
  const std::string maxMemoryHelp =
      "refuse a case whose particles would need more memory than this (e.g. 2GB, 512MiB; default: the machine's)";
  runCmd->add_option("--max-memory", maxMemory, maxMemoryHelp);
  runCmd->add_option("--restart", run.restartFrom,
                     "continue from this checkpoint, in its run folder; the case may change only end_time, outputs, "
                     "stages and checkpoint")
      ->check(CLI::ExistingFile);
  const std::string setHelp =
      "replace a value of the case, e.g. --set simulation.end_time=2s or --set species[glass].density=2600kg/m^3 "
      "(repeatable; list items by index from 0 or by name; the value is YAML); kept in the checkpoint for resume";
  runCmd->add_option("--set", run.overrides, setHelp)->allow_extra_args(false);

  std::string resumeFolder;
  dpm::app::SessionOptions resume;
  auto* resumeCmd = cli.add_subcommand("resume", "continue a stopped run from its newest checkpoint, with its own case");
  resumeCmd->add_option("folder", resumeFolder, "the run folder")->required()->check(CLI::ExistingDirectory);
  resumeCmd->add_option("--steps", resume.maxSteps, "stop again when the run's step count (from its start) reaches this");
  resumeCmd->add_flag("--progress", resume.forceProgress, "show progress even when stderr is not a terminal");
  resumeCmd->add_option("--progress-every", resume.progressLogSeconds, progressEveryHelp)->check(CLI::NonNegativeNumber);
  resumeCmd->add_option("--max-memory", maxMemory, maxMemoryHelp);

  CgArguments cg;
  auto* cgCmd = cli.add_subcommand("cg", "run a case's coarse-graining stages on an earlier run's hdf5 snapshots");
  cgCmd->add_option("case", cg.casePath, "case file with the cg stages (e.g. the run's case.yaml)")->required();
  cgCmd->add_option("--from", cg.fromFolder, "the run folder whose snapshots are coarse-grained")
      ->required()
      ->check(CLI::ExistingDirectory);
  cgCmd->add_option("--snapshots", cg.snapshots, "its hdf5 file (default: the case's first hdf5 output there)");
  cgCmd->add_option("-o,--output", cg.outputFolder, "where the stages' files go (default: FROM/cg_from_snapshots)");
  cgCmd->add_flag("--overwrite", cg.overwrite, "replace an existing output folder");

  std::string inspectFile;
  auto* inspectCmd = cli.add_subcommand("inspect", "print what a checkpoint holds, as JSON");
  inspectCmd->add_option("checkpoint", inspectFile, "checkpoint file (.dpmckpt)")->required();

  std::vector<std::string> checkCases;
  auto* checkCmd = cli.add_subcommand("check", "validate case files without running them");
  checkCmd->add_option("cases", checkCases, "case files")->required();
  checkCmd->add_option("--max-memory", maxMemory, maxMemoryHelp);
  std::vector<std::string> checkOverrides;
  checkCmd->add_option("--set", checkOverrides, setHelp)->allow_extra_args(false);

  auto* schemaCmd = cli.add_subcommand("schema", "print the JSON Schema of case files");
  auto* listCmd = cli.add_subcommand("list", "list the kinds of components and their types");

  std::string kind, type;
  bool markdown = false;
  auto* docCmd = cli.add_subcommand("doc", "document the case language, a kind, or one type");
  docCmd->add_option("kind", kind, "a section of the case (simulation, species, ...) or a kind of component (see 'dpmapp list')");
  docCmd->add_option("type", type, "type within the kind");
  docCmd->add_flag("--markdown", markdown, "the whole reference as Markdown");

  std::string convertCase;
  auto* convertCmd = cli.add_subcommand("convert", "print a case file's tree as JSON (for schema validators)");
  convertCmd->add_option("case", convertCase, "case file")->required();

  std::reverse(args.begin(), args.end());  // CLI11 takes a reversed vector
  try {
    cli.parse(args);
  } catch (const CLI::ParseError& e) {
    const int code = cli.exit(e);
    return code == 0 ? kOk : kUsage;
  }
  dpm::BuildLimits limits;
  if (!maxMemory.empty()) {
    const auto bytes = dpm::parseByteSize(maxMemory);
    if (!bytes) {
      fmt::print(stderr, "error: --max-memory '{}' is not a size; write e.g. 2GB, 512MiB or 3e9\n", maxMemory);
      return kUsage;
    }
    limits.maxMemoryBytes = *bytes;
  }
  run.session.limits = limits;
  resume.limits = limits;
  if (*runCmd) return runCommand(run);
  if (*resumeCmd) return resumeCommand(resumeFolder, resume);
  if (*cgCmd) return cgCommand(cg);
  if (*inspectCmd) return inspectCommand(inspectFile);
  if (*checkCmd) return checkCommand(checkCases, checkOverrides, limits);
  if (*schemaCmd) return schemaCommand();
  if (*listCmd) return listCommand();
  if (*docCmd) return docCommand(kind, type, markdown);
  if (*convertCmd) return convertCommand(convertCase);
  return kUsage;
}

}  // namespace

// Started by mpirun (Open MPI, or another launcher speaking PMI/PMIx)? A plain `dpmapp` is one process and
// does not initialise MPI: Open MPI's singleton start forks a daemon, which costs seconds on some machines
// and buys nothing for one rank.
bool startedByMpiLauncher() {
  for (const char* variable : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_RANK", "PMI_SIZE"})
    if (std::getenv(variable)) return true;
  return false;
}

int main(int argc, char** argv) {
  // Line-buffered even into a file: a batch job's log shows the build summary before the first step, not
  // at exit.
  std::setvbuf(stdout, nullptr, _IOLBF, BUFSIZ);
  const bool mpi = startedByMpiLauncher();
  if (mpi) MPI_Init(&argc, &argv);
  int ranks = 1;
  if (mpi) MPI_Comm_size(MPI_COMM_WORLD, &ranks);
  int code;
  if (ranks > 1) {
    // The engine keeps owned and ghost particles apart already; the exchange between ranks is not built yet.
    int rank = 0;
    MPI_Comm_rank(MPI_COMM_WORLD, &rank);
    if (rank == 0) fmt::print(stderr, "error: dpmapp runs on one MPI rank for now; use 'mpirun -np 1'\n");
    code = dpm::app::kUsage;
  } else {
    code = dispatch(argc, argv);
  }
  if (mpi) MPI_Finalize();
  return code;
}
