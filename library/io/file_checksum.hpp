#pragma once
// A checksum of a file's bytes, to record which source file a run started from and to notice when it has
// changed since: FNV-1a with 64 bits, written "fnv1a64:<16 hex digits>". Not a cryptographic hash: it tells an
// edited or regenerated file from the one recorded, not a forged one. The same hash as the checkpoints' own.
#include <filesystem>
#include <string>

namespace dpm {

// Throws RunError when the file cannot be read.
std::string fileChecksum(const std::filesystem::path& path);

}  // namespace dpm
