#include "io/output.hpp"

#include "core/diagnostics.hpp"

namespace dpm {

void Output::saveState(BinaryWriter&) const { throw RunError("this output cannot be checkpointed yet"); }
void Output::resume(const std::filesystem::path&, BinaryReader&) {
  throw RunError("this output cannot continue after a restart yet");
}

}  // namespace dpm
