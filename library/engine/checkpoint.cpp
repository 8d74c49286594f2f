#include "engine/checkpoint.hpp"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "case/case_overrides.hpp"
#include "case/load_case.hpp"
#include "core/diagnostics.hpp"
#include "engine/build_run.hpp"
#include "io/atomic_file.hpp"
#include "io/binary_stream.hpp"
#include "params/node.hpp"
#include "params/schema.hpp"

namespace dpm {
namespace fs = std::filesystem;

namespace {

constexpr const char* kPrefix = "checkpoint_";
constexpr const char* kExtension = ".dpmckpt";

// What a restart may change: when the run ends, what it writes, what it analyses, when it checkpoints.
bool changeableOnRestart(const std::string& path) {
  return path == "simulation.end_time" || path == "outputs" || path == "stages" || path == "checkpoint";
}

void collectDifferences(const nlohmann::json& was, const nlohmann::json& now, const std::string& path,
                        std::vector<std::string>& out) {
  if (changeableOnRestart(path)) return;
  if (was.is_object() && now.is_object()) {
    for (const auto& [key, value] : was.items())
      collectDifferences(value, now.contains(key) ? now[key] : nlohmann::json(), path.empty() ? key : path + "." + key, out);
    for (const auto& [key, value] : now.items())
      if (!was.contains(key)) collectDifferences(nlohmann::json(), value, path.empty() ? key : path + "." + key, out);
    return;
  }
  if (was.is_array() && now.is_array() && was.size() == now.size()) {
    for (std::size_t i = 0; i < was.size(); ++i)
      collectDifferences(was[i], now[i], path + "[" + std::to_string(i) + "]", out);
    return;
  }
  if (was != now) out.push_back(path);
}

// Where a dotted key path is in the tree (for the message), or the tree's own location.
SourceLocation locate(const Node& tree, const std::string& path) {
  const Node* node = &tree;
  SourceLocation at = tree.where;
  std::istringstream parts(path);
  std::string part;
  while (std::getline(parts, part, '.')) {
    const auto bracket = part.find('[');
    const Node* next = node->find(part.substr(0, bracket));
    if (!next) break;
    node = next;
    at = node->where;
    if (bracket != std::string::npos && node->isSequence()) {
      const std::size_t index = std::stoul(part.substr(bracket + 1));
      if (index >= node->items.size()) break;
      node = &node->items[index];
      at = node->where;
    }
  }
  return at;
}

}  // namespace

CaseSource CaseSource::read(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  if (!in) throw RunError("cannot read the case file '" + path + "'");
  const auto format = caseFormatOf(path);
  return {fs::absolute(path).lexically_normal().string(), format == CaseFormat::Xml ? "xml" : "yaml", text.str(), {}};
}

fs::path checkpointFolder(const fs::path& runFolder) { return runFolder / "checkpoints"; }

fs::path checkpointFileFor(const fs::path& runFolder, long step) {
  char name[64];
  std::snprintf(name, sizeof name, "%s%012ld%s", kPrefix, step, kExtension);
  return checkpointFolder(runFolder) / name;
}

std::vector<fs::path> listCheckpoints(const fs::path& runFolder) {
  std::vector<fs::path> files;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(checkpointFolder(runFolder), ec)) {
    const std::string name = entry.path().filename().string();
    if (entry.is_regular_file() && name.starts_with(kPrefix) && name.ends_with(kExtension)) files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end(), std::greater<>());  // zero-padded steps: the name orders them
  return files;
}

// The checkpoint keeps a sampling stage's state beside the outputs', under a name no output type has.
static std::string samplingStageKey(std::size_t k) { return "stages[" + std::to_string(k) + "]"; }

fs::path runFolderOf(const fs::path& checkpointFile) {
  return fs::absolute(checkpointFile).lexically_normal().parent_path().parent_path();
}

CheckpointContents captureCheckpoint(const RunPlan& plan, const CaseSource& source, const std::string& runRecord) {
  CheckpointContents c;
  c.writer = std::string("dpmapp ") + DPM_VERSION;
  c.casePath = source.path;
  c.caseFormat = source.format;
  c.caseText = source.text;
  c.caseOverrides = source.overrides;
  c.time = plan.simulation->time();
  c.step = plan.simulation->steps();
  BinaryWriter simulation;
  plan.simulation->saveState(simulation);
  c.simulation = simulation.bytes();
  for (std::size_t k = 0; k < plan.outputs.size(); ++k) {
    BinaryWriter state;
    plan.outputs[k]->saveState(state);
    c.outputs.push_back({plan.outputTypes.at(k), state.bytes()});
  }
  for (const auto& [k, stage] : plan.samplingStages) {
    BinaryWriter state;
    stage->saveState(state);
    c.outputs.push_back({samplingStageKey(k), state.bytes()});
  }
  c.runRecord = runRecord;
  return c;
}

fs::path writeCheckpoint(const RunPlan& plan, const CaseSource& source, const std::string& runRecord,
                         const fs::path& runFolder, int keep, const fs::path& supersedes) {
  fs::create_directories(checkpointFolder(runFolder));
  const fs::path file = checkpointFileFor(runFolder, plan.simulation->steps());
  writeCheckpointFile(file, captureCheckpoint(plan, source, runRecord));
  if (!supersedes.empty() && supersedes != file) {
    std::error_code ec;
    fs::remove(supersedes, ec);  // before counting `keep`: it is not one of the run's own
  }
  const auto all = listCheckpoints(runFolder);
  for (std::size_t k = static_cast<std::size_t>(std::max(keep, 1)); k < all.size(); ++k) {
    std::error_code ec;
    fs::remove(all[k], ec);  // an old checkpoint that cannot be removed is only wasted space
  }
  // A run killed while writing leaves its temporary file (never a file under a checkpoint's name): tidy up.
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(checkpointFolder(runFolder), ec)) {
    const std::string name = entry.path().filename().string();
    if (name.starts_with(std::string(".") + kPrefix) && name.find(".tmp") != std::string::npos &&
        entry.path() != temporaryPathFor(file))
      fs::remove(entry.path(), ec);
  }
  return file;
}

void checkRestartCompatible(const LoadedCase& now, const CheckpointContents& checkpoint) {
  Diagnostics read;
  auto stored = readCaseText(checkpoint.caseText, checkpoint.casePath,
                                   checkpoint.caseFormat == "xml" ? CaseFormat::Xml : CaseFormat::Yaml, read);
  if (stored) applyOverrides(*stored, checkpoint.caseOverrides, read);
  if (!stored || !read.empty()) throw FormatError("the case stored in the checkpoint cannot be read: " + read.str());
  std::vector<std::string> differences;
  collectDifferences(treeToJson(*stored), treeToJson(now.tree), "", differences);
  Diagnostics errors;
  for (const auto& key : differences)
    errors.error(locate(now.tree, key), "'" + key + "' differs from the case the checkpoint was written with (" +
                                            checkpoint.casePath + "); a restart may change only simulation.end_time, "
                                            "outputs, stages and checkpoint. Start a new run for other changes");
  const double endTime = now.params.section("simulation").real("end_time");
  if (endTime <= checkpoint.time)
    errors.error(now.params.section("simulation").whereOf("end_time"),
                 "end_time must be later than the checkpoint's time, t = " + std::to_string(checkpoint.time) + " s");
  if (!errors.empty()) throw CaseError(errors);
}

void restoreCheckpoint(RunPlan& plan, const CheckpointContents& checkpoint, const fs::path& runFolder,
                       std::vector<std::string>& notes) {
  BinaryReader simulation(checkpoint.simulation, "the checkpoint's simulation state");
  plan.simulation->restoreState(simulation);
  simulation.expectEnd();
  for (std::size_t k = 0; k < plan.outputs.size(); ++k) {
    if (k < checkpoint.outputs.size() && checkpoint.outputs[k].type == plan.outputTypes.at(k)) {
      BinaryReader state(checkpoint.outputs[k].state, "the checkpoint's state of outputs[" + std::to_string(k) + "]");
      plan.outputs[k]->resume(runFolder, state);
      state.expectEnd();
    } else {
      notes.push_back("outputs[" + std::to_string(k) + "] (" + plan.outputTypes.at(k) +
                      ") is new since the checkpoint: its files start now");
      plan.outputs[k]->open(runFolder);
    }
  }
  for (const auto& [k, stage] : plan.samplingStages) {
    const std::string key = samplingStageKey(k);
    const auto saved = std::find_if(checkpoint.outputs.begin(), checkpoint.outputs.end(),
                                    [&](const auto& o) { return o.type == key; });
    if (saved != checkpoint.outputs.end()) {
      BinaryReader state(saved->state, "the checkpoint's state of stages[" + std::to_string(k) + "]");
      stage->resume(runFolder, state);
      state.expectEnd();
    } else {
      notes.push_back("stages[" + std::to_string(k) + "] is new since the checkpoint: it samples from now on");
      stage->open(runFolder);
    }
  }
}

}  // namespace dpm
