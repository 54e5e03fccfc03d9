// The MPI path (mpirun -n 2: rank 0 coordinates, rank 1 simulates) gives the same history
// as the threaded path for the same seed and budget. Run by ctest through mpirun; exits
// non-zero (and says why) when the two differ.
#include <cstdio>
#include <string>

#include "rled/diagrams/tuning/mpi_evaluator.h"
#include "rled/diagrams/tuning/tuner.h"
#include "rled/diagrams/tuning/tuning_output.h"

int main(int argc, char** argv) {
  using namespace rled::tuning;
  MpiSession session(&argc, &argv);
  TuningProblem p = LoadTuningFile(std::string(RLED_SOURCE_DIR) + "/diagrams/scenarios/short_tune.yaml");
  p.spec.algorithm.global = "GN_ISRES";  // random: the seed must reach every search
  p.spec.budget.max_evaluations = 11;
  const Evaluator evaluator(p.scenario, p.spec);
  const std::vector<double> start = evaluator.space().ValuesIn(p.scenario);
  TunerOptions options;
  options.threads = std::max(1, session.size() - 1);
  const std::optional<TuningOutcome> mpi = RunWithMpi(session, evaluator, [&](const EvaluationBackend& backend) {
    return RunTuning(evaluator.space(), p.spec, start, backend, options);
  });
  if (session.rank() != 0) return 0;
  if (session.size() < 2) {
    std::fprintf(stderr, "tuning_mpi_test: run with at least 2 ranks (mpirun -n 2)\n");
    return 1;
  }
  TunerOptions threaded_options;
  threaded_options.threads = 2;
  const TuningOutcome threaded = RunTuning(evaluator.space(), p.spec, start, evaluator, threaded_options);
  const std::string a = HistoryCsvWithoutTiming(*mpi, p.spec);
  const std::string b = HistoryCsvWithoutTiming(threaded, p.spec);
  if (a != b) {
    std::fprintf(stderr, "tuning_mpi_test: FAILED: the MPI history differs from the threaded one\n--- MPI\n%s--- threaded\n%s",
                 a.c_str(), b.c_str());
    return 1;
  }
  if (static_cast<int>(mpi->history.size()) != p.spec.budget.max_evaluations) {
    std::fprintf(stderr, "tuning_mpi_test: FAILED: %zu evaluations, expected %d\n", mpi->history.size(),
                 p.spec.budget.max_evaluations);
    return 1;
  }
  std::printf("tuning_mpi_test: %d ranks, %zu evaluations, best cost %.9g: MPI == threaded\n", session.size(),
              mpi->history.size(), mpi->best_entry().result.cost);
  return 0;
}
