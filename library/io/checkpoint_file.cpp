#include "io/checkpoint_file.hpp"

#include <fstream>
#include <sstream>

#include "io/atomic_file.hpp"
#include "io/binary_stream.hpp"

namespace dpm {
namespace {

constexpr char kMagic[8] = {'D', 'P', 'M', 'C', 'K', 'P', 'T', '\n'};
constexpr std::size_t kHeaderBytes = 8 + 4 + 4 + 8 + 8;

}  // namespace

// Every byte step is a bijection of the running value, so any single changed byte changes the result;
// random damage goes undetected with probability 2^-64.
std::uint64_t fnv1a64(std::string_view bytes, std::uint64_t running) {
  std::uint64_t h = running;
  for (unsigned char c : bytes) h = (h ^ c) * 0x100000001b3ULL;
  return h;
}

std::string encodeCheckpoint(const CheckpointContents& c) {
  BinaryWriter payload;
  {
    BinaryWriter meta;
    meta.putString(c.writer);
    meta.put(c.time);
    meta.put(c.step);
    payload.putSection("meta", meta);
  }
  {
    BinaryWriter source;
    source.putString(c.casePath);
    source.putString(c.caseFormat);
    source.putString(c.caseText);
    // After the text, so that a file written before overrides existed reads as "none".
    source.put<std::uint64_t>(c.caseOverrides.size());
    for (const auto& o : c.caseOverrides) source.putString(o);
    payload.putSection("case", source);
  }
  {
    BinaryWriter simulation;
    simulation.putString(c.simulation);
    payload.putSection("simulation", simulation);
  }
  {
    BinaryWriter outputs;
    outputs.put<std::uint64_t>(c.outputs.size());
    for (const auto& o : c.outputs) {
      outputs.putString(o.type);
      outputs.putString(o.state);
    }
    payload.putSection("outputs", outputs);
  }
  {
    BinaryWriter record;
    record.putString(c.runRecord);
    payload.putSection("run", record);
  }
  BinaryWriter file;
  for (char m : kMagic) file.put(m);
  file.put<std::uint32_t>(kCheckpointFormatVersion);
  file.put<std::uint32_t>(0);  // flags, none yet
  file.put<std::uint64_t>(payload.bytes().size());
  file.put<std::uint64_t>(fnv1a64(payload.bytes()));
  return file.bytes() + payload.bytes();
}

CheckpointContents decodeCheckpoint(std::string_view bytes, const std::string& name, bool verifyChecksum) {
  BinaryReader header(bytes.substr(0, std::min(bytes.size(), kHeaderBytes)), name);
  if (bytes.size() < 8 || bytes.substr(0, 8) != std::string_view(kMagic, 8))
    header.fail("not a dpmapp checkpoint (the file does not start with the checkpoint signature)");
  if (bytes.size() < kHeaderBytes) header.fail("truncated: the header is incomplete");
  for (int k = 0; k < 8; ++k) header.get<char>();
  const auto version = header.get<std::uint32_t>();
  if (version != kCheckpointFormatVersion)
    header.fail("checkpoint format version " + std::to_string(version) + "; this dpmapp reads version " +
                std::to_string(kCheckpointFormatVersion));
  header.get<std::uint32_t>();
  const auto length = header.get<std::uint64_t>();
  const auto expected = header.get<std::uint64_t>();
  const std::string_view payload = bytes.substr(kHeaderBytes);
  if (payload.size() != length)
    header.fail("truncated or padded: the header announces " + std::to_string(length) + " bytes of data, the file has " +
                std::to_string(payload.size()) + " (was the run killed while copying it?)");
  if (verifyChecksum && fnv1a64(payload) != expected)
    header.fail("damaged: the checksum does not match the data (the file was changed after it was written)");

  BinaryReader in(payload, name);
  CheckpointContents c;
  {
    BinaryReader meta = in.section("meta");
    c.writer = meta.getString();
    c.time = meta.get<double>();
    c.step = meta.get<long>();
    meta.expectEnd();
  }
  {
    BinaryReader source = in.section("case");
    c.casePath = source.getString();
    c.caseFormat = source.getString();
    if (c.caseFormat != "yaml" && c.caseFormat != "xml") source.fail("unknown case format '" + c.caseFormat + "'");
    c.caseText = source.getString();
    if (source.remaining() > 0) {
      const auto n = source.getCount(source.remaining() / 8, "case overrides for the data left");
      for (std::uint64_t k = 0; k < n; ++k) c.caseOverrides.push_back(source.getString());
    }
    source.expectEnd();
  }
  {
    BinaryReader simulation = in.section("simulation");
    c.simulation = simulation.getString();
    simulation.expectEnd();
  }
  {
    BinaryReader outputs = in.section("outputs");
    const auto n = outputs.getCount(outputs.remaining() / 16, "outputs for the data left");
    for (std::uint64_t k = 0; k < n; ++k) {
      CheckpointContents::OutputState o;
      o.type = outputs.getString();
      o.state = outputs.getString();
      c.outputs.push_back(std::move(o));
    }
    outputs.expectEnd();
  }
  {
    BinaryReader record = in.section("run");
    c.runRecord = record.getString();
    record.expectEnd();
  }
  in.expectEnd();
  return c;
}

void writeCheckpointFile(const std::filesystem::path& file, const CheckpointContents& contents) {
  writeFileDurably(file, encodeCheckpoint(contents));
}

CheckpointContents readCheckpointFile(const std::filesystem::path& file) {
  const std::string name = "checkpoint '" + file.string() + "'";
  std::ifstream in(file, std::ios::binary);
  if (!in) throw FormatError(name + ": cannot be opened");
  std::ostringstream bytes;
  bytes << in.rdbuf();
  if (!in && !in.eof()) throw FormatError(name + ": cannot be read");
  return decodeCheckpoint(bytes.view(), name);
}

}  // namespace dpm
