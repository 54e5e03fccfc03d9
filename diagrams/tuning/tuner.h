#pragma once
/// The tuning loop (docs/tuning.md, "How the search runs"): NLopt on the unit box of a
/// ParameterSpace, a global phase then a local phase, as `searches` independent searches.
///
/// Search s (0 ≤ s < K = AlgorithmSpec::searches) runs the global algorithm on the slab
/// s/K ≤ u_0 ≤ (s+1)/K of the box (the first parameter split in K; K = 1: the whole box),
/// then the local algorithm on the whole box from the best point its global phase found
/// (without a global phase: search 0 from the scenario's values, the others from seeded
/// random points of their slab). Each search has a fixed share of the evaluation budget
/// and its own NLopt random seed (nlopt::srand, thread-local), so it is deterministic; the
/// searches run on a pool of threads, and the history is ordered by (search, step), not by
/// completion: the same seed and budget give the same history for any number of threads
/// (or MPI ranks), unless a wall-time limit or SIGINT cuts the run short.
///
/// Constraints: an algorithm that takes inequality constraints (GN_ISRES, LN_COBYLA) gets
/// them as NLopt constraints and minimizes the cost; the others minimize the penalized
/// cost (EvaluationResult::penalized_cost). The best result is the feasible evaluation of
/// lowest cost, or, if none is feasible, the one of lowest penalized cost.

#include <atomic>
#include <functional>
#include <string>
#include <vector>

#include "rled/diagrams/tuning/evaluator.h"
#include "rled/diagrams/tuning/parameter_space.h"
#include "rled/diagrams/tuning/tuning_spec.h"

namespace rled::tuning {

struct HistoryEntry {
  int evaluation = 0;  ///< 1-based position in the history
  std::string phase;   ///< "start" (the scenario's own values), "global" or "local"
  int search = -1;     ///< -1 for the start
  int step = 0;        ///< 1-based evaluation number within its search (0 for the start)
  EvaluationResult result;
};

struct TuningProgress {
  int evaluations = 0;
  int max_evaluations = 0;
  double best_cost = 0.0;  ///< best feasible cost, or best penalized cost while none is feasible
  bool best_feasible = false;
  double elapsed_s = 0.0;
  double eta_s = 0.0;  ///< for the rest of the budget at the mean rate so far
};

struct TunerOptions {
  int threads = 1;
  /// Called after every evaluation, from the evaluating thread, one call at a time.
  std::function<void(const TuningProgress&)> progress;
  /// Set (e.g. by a SIGINT handler) to stop: searches end at their next evaluation
  /// (nlopt::forced_stop) and the history so far is returned.
  const std::atomic<bool>* stop = nullptr;
};

struct TuningOutcome {
  std::vector<HistoryEntry> history;
  int best = -1;  ///< index into history
  /// "budget", "converged" (searches ended before their budget), "time limit" or "interrupted".
  std::string stop_reason;
  double wall_time_s = 0.0;
  int threads = 1;
  const HistoryEntry& best_entry() const { return history.at(static_cast<std::size_t>(best)); }
  const HistoryEntry& start_entry() const { return history.front(); }
};

/// Runs the tuning. `start` are the scenario's values of the parameters (evaluated first,
/// as history entry 1, even outside the bounds; the searches use them clamped).
TuningOutcome RunTuning(const ParameterSpace& space, const TuningSpec& spec, const std::vector<double>& start,
                        const EvaluationBackend& backend, const TunerOptions& options = {});

/// The index of the best entry (see above); -1 for an empty history.
int BestEntry(const std::vector<HistoryEntry>& history);

/// The evaluation budget of each search: {global, local} per search.
std::vector<std::pair<int, int>> SearchBudgets(const TuningSpec& spec);

}  // namespace rled::tuning
