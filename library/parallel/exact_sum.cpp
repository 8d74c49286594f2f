#include "parallel/exact_sum.hpp"

#include <bit>
#include <cmath>
#include <limits>

namespace dpm {
namespace {

constexpr int kMinExponent = -1074;  // the quantum of the smallest subnormal: digit 0's lowest bit
constexpr std::int64_t kDigitMask = (std::int64_t{1} << ExactSum::kDigitBits) - 1;
constexpr std::uint32_t kNormaliseEvery = 1u << 30;  // well within the 2^31 additions a word can take

enum Special { kPlusInfinity, kMinusInfinity, kNaN };

}  // namespace

void ExactSum::add(double x) {
  const std::uint64_t bits = std::bit_cast<std::uint64_t>(x);
  const int exponentField = static_cast<int>((bits >> 52) & 0x7FF);
  std::uint64_t mantissa = bits & ((std::uint64_t{1} << 52) - 1);
  if (exponentField == 0x7FF) {
    ++specials_[mantissa != 0 ? kNaN : (bits >> 63) ? kMinusInfinity : kPlusInfinity];
    return;
  }
  if (exponentField == 0 && mantissa == 0) return;  // +-0
  // x = +-mantissa * 2^exponent, mantissa a 53-bit integer (52 for subnormals).
  int exponent = kMinExponent;
  if (exponentField != 0) mantissa |= std::uint64_t{1} << 52, exponent = exponentField - 1075;
  const int position = exponent - kMinExponent;  // >= 0
  const int word = position / kDigitBits, shift = position % kDigitBits;
  const unsigned __int128 shifted = static_cast<unsigned __int128>(mantissa) << shift;  // < 2^85: three digits
  const std::int64_t sign = (bits >> 63) ? -1 : 1;
  for (int k = 0; k < 3; ++k)
    words_[static_cast<std::size_t>(word + k)] +=
        sign * static_cast<std::int64_t>((shifted >> (kDigitBits * k)) & static_cast<unsigned __int128>(kDigitMask));
  if (++sinceNormalised_ >= kNormaliseEvery) normalise();
}

void ExactSum::normalise() {
  // Carries upwards; an arithmetic shift floors, so every word but the top one ends in [0, 2^32).
  for (int i = 0; i + 1 < kWords; ++i) {
    const std::int64_t carry = words_[static_cast<std::size_t>(i)] >> kDigitBits;
    words_[static_cast<std::size_t>(i)] -= carry * (std::int64_t{1} << kDigitBits);
    words_[static_cast<std::size_t>(i + 1)] += carry;
  }
  sinceNormalised_ = 0;
}

void ExactSum::merge(const ExactSum& other) {
  ExactSum normalisedOther = other;
  normalisedOther.normalise();
  normalise();
  for (int i = 0; i < kWords; ++i) words_[static_cast<std::size_t>(i)] += normalisedOther.words_[static_cast<std::size_t>(i)];
  for (int k = 0; k < 3; ++k) specials_[static_cast<std::size_t>(k)] += other.specials_[static_cast<std::size_t>(k)];
  sinceNormalised_ = 2;  // each word now holds at most two digits' worth
}

double ExactSum::value() const {
  const auto& s = specials_;
  if (s[kNaN] > 0 || (s[kPlusInfinity] > 0 && s[kMinusInfinity] > 0)) return std::numeric_limits<double>::quiet_NaN();
  if (s[kPlusInfinity] > 0) return std::numeric_limits<double>::infinity();
  if (s[kMinusInfinity] > 0) return -std::numeric_limits<double>::infinity();

  ExactSum magnitude = *this;
  magnitude.normalise();
  auto& w = magnitude.words_;
  const bool negative = w[kWords - 1] < 0;
  if (negative) {  // the magnitude of a negative sum: negate every word, then carry again
    for (auto& word : w) word = -word;
    magnitude.normalise();
  }
  int top = kWords - 1;
  while (top >= 0 && w[static_cast<std::size_t>(top)] == 0) --top;
  if (top < 0) return 0.0;
  // The three highest digits (at least 65 significant bits: enough for 53 and the rounding bit), the rest as a
  // sticky bit.
  const int low = top >= 2 ? top - 2 : 0;
  unsigned __int128 head = 0;
  for (int i = top; i >= low; --i)
    head = (head << kDigitBits) | static_cast<unsigned __int128>(static_cast<std::uint64_t>(w[static_cast<std::size_t>(i)]));
  bool sticky = false;
  for (int i = 0; i < low; ++i) sticky |= w[static_cast<std::size_t>(i)] != 0;
  int exponent = kMinExponent + kDigitBits * low;  // of head's lowest bit

  // Round to 53 significant bits. head's lowest bit is 2^-1074 or coarser, so what is left is a double exactly
  // (a subnormal one too: a multiple of 2^-1074 below 2^-1022 has fewer than 53 bits), but for overflow.
  const int length = 128 - (static_cast<std::uint64_t>(head >> 64) != 0
                                ? std::countl_zero(static_cast<std::uint64_t>(head >> 64))
                                : 64 + std::countl_zero(static_cast<std::uint64_t>(head)));
  const int drop = length - 53;
  if (drop > 0) {
    const unsigned __int128 rest = head & ((static_cast<unsigned __int128>(1) << drop) - 1);
    const unsigned __int128 half = static_cast<unsigned __int128>(1) << (drop - 1);
    head >>= drop;
    exponent += drop;
    const bool roundUp = rest > half || (rest == half && (sticky || (head & 1)));
    if (roundUp) ++head;  // may carry to 2^53: ldexp below still gives the right value (or inf)
  }
  const double result = std::ldexp(static_cast<double>(static_cast<std::uint64_t>(head)), exponent);
  return negative ? -result : result;
}

}  // namespace dpm
