// libFuzzer target: the checkpoint reader, from bytes to a restored simulation, as `dpmapp resume` reads a
// checkpoint file.
//
// Input: the bytes of a checkpoint file. decodeCheckpoint runs without its checksum test (a fuzzer cannot
// forge FNV-1a checksums, so with it nearly every input would stop at the header), then the decoded
// simulation state is restored into a simulation built from fuzz/checkpoint_seed.yaml (the scene of the
// seed checkpoints), and the run record is parsed. Output states are decoded by the outputs' resume(),
// which writes files; they are not fuzzed here (their readers use the same bounds-checked BinaryReader).
//
// A FormatError (a file dpmapp refuses with a message) is the expected outcome of almost every input.
// Anything else is a bug: a crash, a sanitizer report, any other exception, a hang or excessive memory.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "case/load_case.hpp"
#include "engine/build_run.hpp"
#include "engine/run_summary.hpp"
#include "io/binary_stream.hpp"
#include "io/checkpoint_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const dpm::LoadedCase scene = dpm::loadCase(DPM_SOURCE_DIR "/fuzz/checkpoint_seed.yaml");
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  try {
    const dpm::CheckpointContents c = dpm::decodeCheckpoint(bytes, "fuzz input", /*verifyChecksum=*/false);
    dpm::RunHistory::fromJson(c.runRecord);
    dpm::RunPlan plan = dpm::buildRun(scene);
    dpm::BinaryReader state(c.simulation, "simulation state");
    plan.simulation->restoreState(state);
    state.expectEnd();
    for (int k = 0; k < 3; ++k) plan.simulation->step();  // a restored state must be steppable
  } catch (const dpm::FormatError&) {
    // Expected: refused with a message.
  } catch (const dpm::RunError&) {
    // Also acceptable after a restore: a state that passed the checks but cannot be stepped (particles
    // overlapping far too much, a non-finite velocity) stops the run with a message.
  }
  return 0;
}
