#include "parallel/mpi_communicator.hpp"

#include <mpi.h>

#include <stdexcept>
#include <string>

namespace dpm {
namespace {

void check(int status, const char* what) {
  if (status != MPI_SUCCESS) throw std::runtime_error(std::string("MPI call failed: ") + what);
}

}  // namespace

MpiCommunicator::MpiCommunicator() {
  int initialised = 0;
  MPI_Initialized(&initialised);
  if (!initialised) throw std::logic_error("MpiCommunicator needs MPI_Init first");
  check(MPI_Comm_rank(MPI_COMM_WORLD, &rank_), "MPI_Comm_rank");
  check(MPI_Comm_size(MPI_COMM_WORLD, &size_), "MPI_Comm_size");
}

void MpiCommunicator::allreduceMax(double* values, std::size_t count) const {
  check(MPI_Allreduce(MPI_IN_PLACE, values, static_cast<int>(count), MPI_DOUBLE, MPI_MAX, MPI_COMM_WORLD),
        "MPI_Allreduce (max)");
}

void MpiCommunicator::allreduceSum(double* values, std::size_t count) const {
  check(MPI_Allreduce(MPI_IN_PLACE, values, static_cast<int>(count), MPI_DOUBLE, MPI_SUM, MPI_COMM_WORLD),
        "MPI_Allreduce (sum)");
}

void MpiCommunicator::allreduceExact(ExactSum& sum) const {
  // Words below 2^32 after normalisation: the sum over up to 2^31 ranks fits an int64 exactly.
  sum.normalise();
  check(MPI_Allreduce(MPI_IN_PLACE, sum.words().data(), ExactSum::kWords, MPI_INT64_T, MPI_SUM, MPI_COMM_WORLD),
        "MPI_Allreduce (exact sum)");
  check(MPI_Allreduce(MPI_IN_PLACE, sum.specials().data(), static_cast<int>(sum.specials().size()), MPI_INT64_T,
                      MPI_SUM, MPI_COMM_WORLD),
        "MPI_Allreduce (exact sum, non-finite terms)");
}

void MpiCommunicator::barrier() const { check(MPI_Barrier(MPI_COMM_WORLD), "MPI_Barrier"); }

}  // namespace dpm
