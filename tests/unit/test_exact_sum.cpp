// ExactSum (library/parallel/exact_sum.hpp): the correctly rounded exact sum, the same bits in any order and
// however the terms are split into merged partial sums. References are exact by construction: sums whose exact
// value is a known double, and random sums checked against an exact integer sum of the same terms scaled to
// integers (terms chosen as multiples of 2^-40 below 2^20, so that the scaled sum fits an __int128).
#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "parallel/exact_sum.hpp"

using namespace dpm;

namespace {

double sumOf(const std::vector<double>& terms) {
  ExactSum s;
  for (double x : terms) s.add(x);
  return s.value();
}

std::uint64_t bitsOf(double x) { return std::bit_cast<std::uint64_t>(x); }

}  // namespace

TEST(ExactSum, SumsWhatFloatingPointLosesExactly) {
  EXPECT_EQ(sumOf({1.0, 1e-300, -1.0}), 1e-300);          // naive: 0
  EXPECT_EQ(sumOf({1e308, 1e308, -1e308}), 1e308);        // naive: inf
  EXPECT_EQ(sumOf({std::ldexp(1.0, 53), 1.0, 1.0}), std::ldexp(1.0, 53) + 2);  // naive: 2^53 (1 lost twice)
  EXPECT_EQ(sumOf({}), 0.0);
  EXPECT_EQ(sumOf({3.5, -3.5}), 0.0);
  EXPECT_EQ(sumOf({-2.5, 1.0}), -1.5);
  // The exact value of 0.1 + 0.2 - 0.3 in doubles is 2^-55 (0.1 = 3602879701896397 / 2^55, 0.2 twice that,
  // 0.3 = 5404319552844595.5 / 2^54 ...): computed here from the terms' exact binary values.
  EXPECT_EQ(sumOf({0.1, 0.2, -0.3}), std::ldexp(1.0, -55));
}

// Round to nearest, ties to even, at the 53rd bit: 2^53 + 1 is a tie (to 2^53, even), 2^53 + 3 a tie (to
// 2^53 + 4), and a tie with anything below it rounds up.
TEST(ExactSum, RoundsToNearestWithTiesToEven) {
  const double big = std::ldexp(1.0, 53);
  EXPECT_EQ(sumOf({big, 1.0}), big);
  EXPECT_EQ(sumOf({big, 3.0}), big + 4);
  EXPECT_EQ(sumOf({big, 1.0, std::ldexp(1.0, -200)}), big + 2);
  EXPECT_EQ(sumOf({big, 1.0, -std::ldexp(1.0, -200)}), big);
  EXPECT_EQ(sumOf({-big, -1.0, -std::ldexp(1.0, -200)}), -(big + 2));
}

TEST(ExactSum, HandlesSubnormalsAndTheRangesEnds) {
  const double tiny = std::numeric_limits<double>::denorm_min();
  EXPECT_EQ(sumOf({tiny, tiny, tiny}), 3 * tiny);
  EXPECT_EQ(sumOf({std::numeric_limits<double>::min(), -tiny}), std::numeric_limits<double>::min() - tiny);
  const double max = std::numeric_limits<double>::max();
  EXPECT_EQ(sumOf({max, max, -max}), max);
  EXPECT_EQ(sumOf({max, max}), std::numeric_limits<double>::infinity());
  EXPECT_EQ(sumOf({-max, -max}), -std::numeric_limits<double>::infinity());
  EXPECT_EQ(sumOf({max, tiny}), max);
}

TEST(ExactSum, NonFiniteTermsActAsInIeeeAddition) {
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_EQ(sumOf({1.0, inf}), inf);
  EXPECT_EQ(sumOf({1.0, -inf}), -inf);
  EXPECT_TRUE(std::isnan(sumOf({inf, -inf})));
  EXPECT_TRUE(std::isnan(sumOf({1.0, std::nan("")})));
}

// Random terms of random signs that are multiples of 2^-40 below 2^20: their exact sum, as an integer count of
// 2^-40, fits an __int128; rounded to a double once (the reference), it must equal ExactSum's bits.
TEST(ExactSum, EqualsTheExactIntegerSumRounded) {
  std::mt19937_64 rng(5);
  for (int trial = 0; trial < 200; ++trial) {
    std::vector<double> terms;
    __int128 exact = 0;
    const int n = 1 + static_cast<int>(rng() % 2000);
    for (int i = 0; i < n; ++i) {
      const int bits = 1 + static_cast<int>(rng() % 53);  // a random number of significant bits
      const std::int64_t units = static_cast<std::int64_t>(rng() >> (64 - bits)) * ((rng() & 1) ? 1 : -1);
      const int scale = static_cast<int>(rng() % 8);     // 2^0 .. 2^7 units of 2^-40 ... up to ~2^20
      terms.push_back(std::ldexp(static_cast<double>(units), scale - 40));
      exact += static_cast<__int128>(units) << scale;
    }
    // The reference: the integer rounded to 53 bits (long double has 64; then to double: double rounding is
    // avoided by rounding the integer itself).
    const bool negative = exact < 0;
    unsigned __int128 mag = negative ? static_cast<unsigned __int128>(-exact) : static_cast<unsigned __int128>(exact);
    int shift = 0;
    while ((mag >> shift) >= (static_cast<unsigned __int128>(1) << 53)) ++shift;
    if (shift > 0) {
      const unsigned __int128 rest = mag & ((static_cast<unsigned __int128>(1) << shift) - 1);
      const unsigned __int128 half = static_cast<unsigned __int128>(1) << (shift - 1);
      mag >>= shift;
      if (rest > half || (rest == half && (mag & 1))) ++mag;
    }
    const double reference = (negative ? -1.0 : 1.0) * std::ldexp(static_cast<double>(static_cast<std::uint64_t>(mag)), shift - 40);
    EXPECT_EQ(bitsOf(sumOf(terms)), bitsOf(reference)) << "trial " << trial;
  }
}

// The same terms in other orders, and split into partial sums merged in other ways: identical bits. Terms
// spanning 600 orders of magnitude with heavy cancellation.
TEST(ExactSum, GivesTheSameBitsInAnyOrderAndAnySplit) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> mantissa(-1, 1);
  std::vector<double> terms;
  for (int i = 0; i < 5000; ++i) terms.push_back(std::ldexp(mantissa(rng), static_cast<int>(rng() % 600) - 300));
  for (int i = 0; i < 1000; ++i) terms.push_back(-terms[static_cast<std::size_t>(i)]);
  const std::uint64_t reference = bitsOf(sumOf(terms));
  for (int trial = 0; trial < 20; ++trial) {
    std::shuffle(terms.begin(), terms.end(), rng);
    EXPECT_EQ(bitsOf(sumOf(terms)), reference);
    const int parts = 1 + trial % 7;  // 'ranks'
    std::vector<ExactSum> partial(static_cast<std::size_t>(parts));
    for (std::size_t i = 0; i < terms.size(); ++i) partial[rng() % static_cast<std::size_t>(parts)].add(terms[i]);
    ExactSum merged;
    for (auto& p : partial) merged.merge(p);
    EXPECT_EQ(bitsOf(merged.value()), reference) << parts << " parts";
  }
}

// Normalised words add as integers (what an MPI_SUM of MPI_INT64_T does): the same value as merging.
TEST(ExactSum, NormalisedWordsAddAsIntegers) {
  ExactSum a, b;
  for (int i = 0; i < 1000; ++i) a.add(std::ldexp(1.0 + i, -i)), b.add(-std::ldexp(0.5 + i, 3 - i));
  ExactSum merged = a;
  merged.merge(b);
  a.normalise(), b.normalise();
  ExactSum byWords;
  for (int i = 0; i < ExactSum::kWords; ++i) byWords.words()[static_cast<std::size_t>(i)] = a.words()[static_cast<std::size_t>(i)] + b.words()[static_cast<std::size_t>(i)];
  EXPECT_EQ(bitsOf(byWords.value()), bitsOf(merged.value()));
}
