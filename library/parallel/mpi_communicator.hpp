#pragma once
// The Communicator of a run started by mpirun: MPI_COMM_WORLD. MPI must be initialised before one is made
// (app/main.cpp does it when a launcher's variables are set) and finalised after the last is gone.
#include "parallel/communicator.hpp"

namespace dpm {

class MpiCommunicator final : public Communicator {
 public:
  MpiCommunicator();
  int rank() const override { return rank_; }
  int size() const override { return size_; }
  void allreduceMax(double* values, std::size_t count) const override;
  void allreduceSum(double* values, std::size_t count) const override;
  // The normalised words and the non-finite counts are integers: their MPI sum is exact, whatever the
  // reduction tree, so every rank reads the same correctly rounded value.
  void allreduceExact(ExactSum& sum) const override;
  void barrier() const override;

 private:
  int rank_ = 0, size_ = 1;
};

}  // namespace dpm
