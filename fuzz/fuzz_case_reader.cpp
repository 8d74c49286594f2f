// libFuzzer target: the case-file reader, from bytes to validated Params, as `dpmapp check` reads a file.
//
// Input: one format byte, then the case text. The format byte's lowest bit chooses the reader: 1 = YAML,
// 0 = XML ('y' = 0x79 and 'x' = 0x78 are what scripts/fuzz.sh puts before the seed files).
// The text goes through loadCaseText, the code path loadCase takes after reading the file: the YAML or XML
// reader, the root check and validation against the case spec. buildRun is not called here: building the
// scene may legitimately allocate whatever particle count a valid case asks for (fuzz_case_run builds and
// steps accepted cases, under a memory limit).
//
// A CaseError (a case the user gets messages for) is the expected outcome of almost every input. Anything
// else is a bug: a crash, a sanitizer report, any other exception (it escapes and aborts), a hang or
// excessive memory (scripts/fuzz.sh runs with -timeout and -rss_limit_mb).
//
// DPM_FUZZ_VERBOSE=1 build-fuzz/fuzz/fuzz_case_reader <file>... prints what each input gave (for triage).
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "case/load_case.hpp"
#include "core/diagnostics.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const dpm::CaseFormat format = (data[0] & 1) ? dpm::CaseFormat::Yaml : dpm::CaseFormat::Xml;
  const std::string text(reinterpret_cast<const char*>(data + 1), size - 1);
  const std::string name = format == dpm::CaseFormat::Yaml ? "fuzz.yaml" : "fuzz.xml";
  static const bool verbose = std::getenv("DPM_FUZZ_VERBOSE") != nullptr;
  try {
    const dpm::LoadedCase loaded = dpm::loadCaseText(text, name, format);
    if (verbose) std::fprintf(stderr, "%s: valid\n", name.c_str());
  } catch (const dpm::CaseError& e) {
    // Expected. Every message must also be printable, as `dpmapp check` prints them.
    for (const auto& d : e.diagnostics().items()) {
      const std::string line = d.str();
      if (verbose) std::fprintf(stderr, "%s\n", line.c_str());
    }
  }
  return 0;
}
