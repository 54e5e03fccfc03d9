#pragma once
/// Tuning across machines (rled::tuning_mpi, built when CMake finds MPI): rank 0 runs the
/// tuner (tuner.h); its search threads submit candidates to a dispatcher, which owns every
/// MPI call (on rank 0's main thread, so MPI_THREAD_FUNNELED suffices) and sends each
/// candidate to an idle worker rank; ranks 1..N-1 simulate. Since each search is
/// deterministic and the history is ordered by (search, step), the same seed and budget
/// give the same history as the threaded path (tests/diagrams/tuning/tuning_mpi_test.cc).
///
///   mpirun -n 3 rled tune my_tune.yaml     # 1 coordinator, 2 simulating ranks

#include <functional>
#include <optional>

#include "rled/diagrams/tuning/evaluator.h"
#include "rled/diagrams/tuning/tuner.h"

namespace rled::tuning {

/// MPI_Init_thread (MPI_THREAD_FUNNELED) in the constructor, MPI_Finalize in the destructor.
class MpiSession {
 public:
  MpiSession(int* argc, char*** argv);
  ~MpiSession();
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;
  int rank() const { return rank_; }
  int size() const { return size_; }

 private:
  int rank_ = 0;
  int size_ = 1;
};

/// Whether this process was started by mpirun/mpiexec (OpenMPI's or a PMI environment).
bool LaunchedByMpirun();

/// Rank 0: runs `coordinate` on a new thread with a backend that evaluates on the worker
/// ranks (with one rank only: `local`), dispatches until it returns, stops the workers and
/// returns its result (rethrowing its exception after stopping them). Other ranks:
/// evaluate candidates with `local` until rank 0 is done; return std::nullopt.
std::optional<TuningOutcome> RunWithMpi(const MpiSession& session, const EvaluationBackend& local,
                                        const std::function<TuningOutcome(const EvaluationBackend&)>& coordinate);

}  // namespace rled::tuning
