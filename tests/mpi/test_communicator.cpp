// The communicator under mpirun (ctest mpi_np1 .. mpi_np4): reductions give every rank the closed-form result,
// and exact sums of terms split over the ranks in two different ways give the same bits as one process adding
// them all, on every rank. Each rank runs every test; mpirun fails if any rank does.
#include <gtest/gtest.h>
#include <mpi.h>

#include <bit>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "parallel/mpi_communicator.hpp"

using namespace dpm;

namespace {

// The same terms on every rank (one seed): values over 600 orders of magnitude, with cancellation.
std::vector<double> sharedTerms() {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> mantissa(-1, 1);
  std::vector<double> terms;
  for (int i = 0; i < 20000; ++i) terms.push_back(std::ldexp(mantissa(rng), static_cast<int>(rng() % 600) - 300));
  for (int i = 0; i < 5000; ++i) terms.push_back(-terms[static_cast<std::size_t>(3 * i)]);
  return terms;
}

}  // namespace

TEST(MpiCommunicator, KnowsItsRankAndSize) {
  const MpiCommunicator comm;
  int size = 0;
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  EXPECT_EQ(comm.size(), size);
  EXPECT_GE(comm.rank(), 0);
  EXPECT_LT(comm.rank(), size);
}

// Rank r contributes (r + 1, -r, 2^-r): the max is (size, 0, 1), the sum (size(size+1)/2, -size(size-1)/2,
// 2 - 2^(1-size)), all exact in doubles.
TEST(MpiCommunicator, ReducesMaximaAndSums) {
  const MpiCommunicator comm;
  const int r = comm.rank(), n = comm.size();
  double maxima[3] = {r + 1.0, -static_cast<double>(r), std::ldexp(1.0, -r)};
  comm.allreduceMax(maxima, 3);
  EXPECT_EQ(maxima[0], n);
  EXPECT_EQ(maxima[1], 0.0);
  EXPECT_EQ(maxima[2], 1.0);
  double sums[3] = {r + 1.0, -static_cast<double>(r), std::ldexp(1.0, -r)};
  comm.allreduceSum(sums, 3);
  EXPECT_EQ(sums[0], n * (n + 1) / 2.0);
  EXPECT_EQ(sums[1], -n * (n - 1) / 2.0);
  EXPECT_EQ(sums[2], 2 - std::ldexp(1.0, 1 - n));
}

// Terms dealt round-robin, then in contiguous blocks: both give the serial sum's bits on every rank.
TEST(MpiCommunicator, ExactSumsAreTheSameBitsAsOneProcess) {
  const MpiCommunicator comm;
  const auto terms = sharedTerms();
  ExactSum serial;
  for (double x : terms) serial.add(x);
  const std::uint64_t want = std::bit_cast<std::uint64_t>(serial.value());

  ExactSum dealt;
  for (std::size_t i = static_cast<std::size_t>(comm.rank()); i < terms.size(); i += static_cast<std::size_t>(comm.size()))
    dealt.add(terms[i]);
  comm.allreduceExact(dealt);
  EXPECT_EQ(std::bit_cast<std::uint64_t>(dealt.value()), want);

  ExactSum block;
  const std::size_t per = (terms.size() + static_cast<std::size_t>(comm.size()) - 1) / static_cast<std::size_t>(comm.size());
  for (std::size_t i = per * static_cast<std::size_t>(comm.rank()); i < std::min(terms.size(), per * (comm.rank() + 1u)); ++i)
    block.add(terms[i]);
  comm.allreduceExact(block);
  EXPECT_EQ(std::bit_cast<std::uint64_t>(block.value()), want);
  // ... and the plain floating-point sum of the partial sums generally does not (not asserted: it may agree).
}

// A non-finite term on the last rank reaches every rank.
TEST(MpiCommunicator, ExactSumsCarryInfinitiesOver) {
  const MpiCommunicator comm;
  ExactSum s;
  s.add(1.0);
  if (comm.rank() == comm.size() - 1) s.add(-std::numeric_limits<double>::infinity());
  comm.allreduceExact(s);
  EXPECT_EQ(s.value(), -std::numeric_limits<double>::infinity());
}

int main(int argc, char** argv) {
  MPI_Init(&argc, &argv);
  testing::InitGoogleTest(&argc, argv);
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  if (rank != 0) {  // one report: rank 0's; the others print only their failures
    auto& listeners = testing::UnitTest::GetInstance()->listeners();
    delete listeners.Release(listeners.default_result_printer());
  }
  const int failed = RUN_ALL_TESTS();
  int anyFailed = 0;
  MPI_Allreduce(&failed, &anyFailed, 1, MPI_INT, MPI_MAX, MPI_COMM_WORLD);
  MPI_Finalize();
  return anyFailed;
}
