#pragma once
// What the engine asks of the processes it runs on (docs/design/mpi-plan.md): their number and this one's rank,
// reductions of small arrays (the step's consensus: rebuild, stop, error), exact sums that give the same bits on
// any number of ranks (ExactSum), and a barrier. One process without mpirun uses SerialCommunicator, whose
// calls do nothing and cost nothing; under mpirun, MpiCommunicator (parallel/mpi_communicator.hpp).
#include <cstddef>

#include "parallel/exact_sum.hpp"

namespace dpm {

class Communicator {
 public:
  virtual ~Communicator() = default;
  virtual int rank() const = 0;
  virtual int size() const = 0;
  bool isRoot() const { return rank() == 0; }
  // In place: every rank ends with the elementwise maximum (sum) over ranks.
  virtual void allreduceMax(double* values, std::size_t count) const = 0;
  virtual void allreduceSum(double* values, std::size_t count) const = 0;
  // In place: every rank ends with the merged sum of every rank's terms (the same bits everywhere, and the
  // same as one process adding them all).
  virtual void allreduceExact(ExactSum& sum) const = 0;
  virtual void barrier() const = 0;
};

// One process: the reductions are the identity.
class SerialCommunicator final : public Communicator {
 public:
  int rank() const override { return 0; }
  int size() const override { return 1; }
  void allreduceMax(double*, std::size_t) const override {}
  void allreduceSum(double*, std::size_t) const override {}
  void allreduceExact(ExactSum&) const override {}
  void barrier() const override {}
};

}  // namespace dpm
