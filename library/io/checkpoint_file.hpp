#pragma once
// The checkpoint file: a fixed header (magic, format version, payload length, 64-bit FNV-1a checksum of
// the payload) followed by named sections. The whole file is checked before any section is read, so a
// truncated, damaged or foreign file is refused with a message, never half-restored. Layout: docs/restart.md.
//
// Why not HDF5: a checkpoint must be verified as a whole before anything trusts it, and its reader must
// survive any bytes (it is fuzzed); a flat checked format does both in a page of code, and HDF5 stays the
// format of the data users read (io/hdf5_output.cpp).
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace dpm {

inline constexpr std::uint32_t kCheckpointFormatVersion = 1;

struct CheckpointContents {
  std::string writer;      // "dpmapp 0.1.0 (git abc123)"
  std::string casePath;    // absolute path of the case file the run started from
  std::string caseFormat;  // "yaml" or "xml"
  std::string caseText;    // its text, as it was when the run started
  std::vector<std::string> caseOverrides;  // --set KEY=VALUE applied to it, in order (none in older files)
  double time = 0;
  long step = 0;
  std::string simulation;  // Simulation::saveState
  struct OutputState {
    std::string type;      // the output's type in the case, to match it on restart
    std::string state;     // Output::saveState
  };
  std::vector<OutputState> outputs;
  std::string runRecord;   // JSON: wall time so far, restarts (for summary.json)
};

std::string encodeCheckpoint(const CheckpointContents& contents);
// FNV-1a, 64 bit: the checkpoint's checksum, and `dpmapp inspect`'s digest of a state. `running` continues
// the hash of earlier bytes (a file read in pieces: io/file_checksum.hpp).
constexpr std::uint64_t kFnv1a64Basis = 0xcbf29ce484222325ULL;
std::uint64_t fnv1a64(std::string_view bytes, std::uint64_t running = kFnv1a64Basis);
// `name` is used in messages. Throws FormatError. `verifyChecksum` is false only for the fuzzer, so that it
// reaches the section parser.
CheckpointContents decodeCheckpoint(std::string_view bytes, const std::string& name, bool verifyChecksum = true);

// Atomic: written under a temporary name, flushed to disk and renamed.
void writeCheckpointFile(const std::filesystem::path& file, const CheckpointContents& contents);
CheckpointContents readCheckpointFile(const std::filesystem::path& file);  // throws FormatError

}  // namespace dpm
