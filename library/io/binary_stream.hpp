#pragma once
// Little binary writer and bounds-checked reader for checkpoints: raw bytes of plain values (so that
// doubles survive bit for bit), length-prefixed strings and arrays, and named sections. The reader checks
// every length against what is left before it allocates or copies anything, so a truncated or hostile
// file ends in a FormatError, never in a crash or a huge allocation.
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "core/vec.hpp"

namespace dpm {

class FormatError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class BinaryWriter {
 public:
  template <class T>
  void put(const T& value) {
    static_assert(std::is_trivially_copyable_v<T>);
    bytes_.append(reinterpret_cast<const char*>(&value), sizeof(T));
  }
  void put(const Vec3& v) {
    for (int a = 0; a < 3; ++a) put(v[a]);
  }
  void putString(std::string_view s) {
    put<std::uint64_t>(s.size());
    bytes_.append(s);
  }
  template <class T>
  void putArray(const std::vector<T>& values) {
    put<std::uint64_t>(values.size());
    for (const auto& v : values) put(v);
  }
  // A named, length-prefixed block: readers can check they are where they think they are.
  void putSection(std::string_view name, const BinaryWriter& content) {
    putString(name);
    putString(content.bytes());
  }
  const std::string& bytes() const { return bytes_; }

 private:
  std::string bytes_;
};

class BinaryReader {
 public:
  // `what` names the data in messages ("checkpoint 'run/checkpoints/x.dpmckpt'").
  BinaryReader(std::string_view bytes, std::string what) : bytes_(bytes), what_(std::move(what)) {}

  template <class T>
  T get() {
    static_assert(std::is_trivially_copyable_v<T>);
    need(sizeof(T), "a value");
    T value;
    std::memcpy(&value, bytes_.data() + at_, sizeof(T));
    at_ += sizeof(T);
    return value;
  }
  Vec3 getVec3() {
    Vec3 v;
    for (int a = 0; a < 3; ++a) v[a] = get<double>();
    return v;
  }
  bool getBool() {
    const auto b = get<std::uint8_t>();
    if (b > 1) fail("a flag is neither 0 nor 1");
    return b == 1;
  }
  std::string_view getBytes() {
    const auto n = get<std::uint64_t>();
    need(n, "a string");
    const std::string_view s = bytes_.substr(at_, n);
    at_ += n;
    return s;
  }
  std::string getString() { return std::string(getBytes()); }
  template <class T>
  std::vector<T> getArray() {
    const auto n = get<std::uint64_t>();
    const std::size_t each = std::is_same_v<T, Vec3> ? 3 * sizeof(double) : sizeof(T);
    if (n > remaining() / each) fail("an array claims " + std::to_string(n) + " entries, more than the data left");
    std::vector<T> values(n);
    for (auto& v : values) {
      if constexpr (std::is_same_v<T, Vec3>)
        v = getVec3();
      else
        v = get<T>();
    }
    return values;
  }
  // The next section, which must have this name.
  BinaryReader section(std::string_view name) {
    const std::string found(getBytes());
    if (found != name) fail("expected section '" + std::string(name) + "', found '" + printable(found) + "'");
    return BinaryReader(getBytes(), what_ + ", section '" + std::string(name) + "'");
  }
  std::size_t remaining() const { return bytes_.size() - at_; }
  void expectEnd() const {
    if (remaining() != 0) fail(std::to_string(remaining()) + " unexpected bytes at the end");
  }
  // A count that must not exceed `limit` (sizes in the file are checked against what the case allows).
  std::uint64_t getCount(std::uint64_t limit, const char* of) {
    const auto n = get<std::uint64_t>();
    if (n > limit) fail(std::string("too many ") + of + " (" + std::to_string(n) + ", at most " + std::to_string(limit) + ")");
    return n;
  }
  // A state's version number, which must be the one this build writes (`what` names the state in the message).
  void expectVersion(std::uint32_t expected, const std::string& what) {
    if (const auto v = get<std::uint32_t>(); v != expected)
      fail(what + " state version " + std::to_string(v) + ", this dpmapp reads " + std::to_string(expected));
  }
  [[noreturn]] void fail(const std::string& message) const { throw FormatError(what_ + ": " + message); }

 private:
  void need(std::uint64_t n, const char* what) const {
    if (n > remaining()) fail(std::string("truncated: ") + what + " needs " + std::to_string(n) + " bytes, " +
                              std::to_string(remaining()) + " left");
  }
  static std::string printable(const std::string& s) {
    std::string out;
    for (char c : s.substr(0, 40)) out += (c >= 32 && c < 127) ? c : '?';
    return out;
  }
  std::string_view bytes_;
  std::size_t at_ = 0;
  std::string what_;
};

}  // namespace dpm
