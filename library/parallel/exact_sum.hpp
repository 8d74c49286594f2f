#pragma once
// An exact, order-independent sum of doubles: every double is an integer multiple of 2^-1074, so a fixed-point
// integer wide enough for the whole exponent range holds any sum of them exactly. The value is rounded to the
// nearest double (ties to even) only when it is read, so the result is the correctly rounded exact sum: the same
// bits whatever the order of the terms or how they were split into partial sums (ranks, threads) and merged.
// That is what a decomposition-independent reduction needs (docs/design/mpi-plan.md): a plain floating-point
// MPI_Allreduce gives bits that depend on the number of ranks and on the reduction tree.
//
// Cost: 9-15 ns per term measured here (three integer additions and a bit decomposition), 580 bytes per
// accumulator; the partial sums of several ranks merge by adding their words, which are integers (MPI_INT64_T,
// MPI_SUM) once normalised. Infinities and NaNs are counted apart and give +inf, -inf or NaN as IEEE addition would.
#include <array>
#include <cstdint>

namespace dpm {

class ExactSum {
 public:
  // 32-bit digits in 64-bit words: 2^31 additions fit before a carry must be propagated.
  static constexpr int kDigitBits = 32;
  static constexpr int kWords = 69;  // 2,208 bits: 2^-1074 .. 2^1024, 53 bits of mantissa and the carries' room

  void add(double x);
  ExactSum& operator+=(double x) {
    add(x);
    return *this;
  }
  // Adds another partial sum (of another rank or thread): the result is as if every term had been added here.
  void merge(const ExactSum& other);
  // The exact sum rounded to the nearest double (ties to even); +-inf beyond the double range.
  double value() const;
  void clear() { *this = ExactSum(); }

  // For reductions over ranks: after normalise() every word is a digit in [0, 2^32) but the top one (which
  // carries the sign), so words of up to 2^31 partial sums add without overflow.
  void normalise();
  std::array<std::int64_t, kWords>& words() { return words_; }
  // The non-finite terms seen: +inf, -inf, NaN (to be summed over ranks too).
  std::array<std::int64_t, 3>& specials() { return specials_; }

 private:
  std::array<std::int64_t, kWords> words_{};
  std::array<std::int64_t, 3> specials_{};
  std::uint32_t sinceNormalised_ = 0;
};

}  // namespace dpm
