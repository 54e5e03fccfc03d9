#include "rled/diagrams/tuning/tuner.h"

#include <nlopt.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <exception>
#include <mutex>
#include <optional>
#include <random>
#include <thread>

namespace rled::tuning {
namespace {

using Clock = std::chrono::steady_clock;

nlopt::algorithm AlgorithmFromName(const std::string& name) {
  if (name == "GN_DIRECT_L") return nlopt::GN_DIRECT_L;
  if (name == "GN_ISRES") return nlopt::GN_ISRES;
  if (name == "GN_MLSL") return nlopt::GN_MLSL;
  if (name == "GN_MLSL_LDS") return nlopt::GN_MLSL_LDS;
  if (name == "LN_BOBYQA") return nlopt::LN_BOBYQA;
  if (name == "LN_COBYLA") return nlopt::LN_COBYLA;
  if (name == "LN_SBPLX") return nlopt::LN_SBPLX;
  throw std::invalid_argument("tuning.algorithm: unknown NLopt algorithm '" + name + "'");
}

// Better: feasible beats infeasible; then lower cost (feasible) or penalized cost.
bool Better(const EvaluationResult& a, const EvaluationResult& b) {
  if (a.feasible != b.feasible) return a.feasible;
  return a.feasible ? a.cost < b.cost : a.penalized_cost < b.penalized_cost;
}

// State shared by all searches: progress and stopping.
class Shared {
 public:
  Shared(const TunerOptions& options, int budget, double max_time_s)
      : options_(options), budget_(budget), start_(Clock::now()) {
    if (max_time_s > 0) deadline_ = start_ + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(max_time_s));
  }
  bool interrupted() const { return options_.stop != nullptr && options_.stop->load(); }
  bool timed_out() const { return deadline_ && Clock::now() >= *deadline_; }
  bool should_stop() const { return interrupted() || timed_out(); }
  void Record(const EvaluationResult& r) {
    std::lock_guard<std::mutex> lock(mutex_);
    ++evaluations_;
    if (!best_ || Better(r, *best_)) best_ = r;
    if (!options_.progress) return;
    TuningProgress p;
    p.evaluations = evaluations_;
    p.max_evaluations = budget_;
    p.best_cost = best_->feasible ? best_->cost : best_->penalized_cost;
    p.best_feasible = best_->feasible;
    p.elapsed_s = std::chrono::duration<double>(Clock::now() - start_).count();
    p.eta_s = p.elapsed_s / evaluations_ * std::max(0, budget_ - evaluations_);
    options_.progress(p);
  }
  int evaluations() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return evaluations_;
  }

 private:
  const TunerOptions& options_;
  int budget_;
  Clock::time_point start_;
  std::optional<Clock::time_point> deadline_;
  mutable std::mutex mutex_;
  int evaluations_ = 0;
  std::optional<EvaluationResult> best_;
};

// One search: its NLopt runs, its evaluations.
class Search {
 public:
  Search(int index, const ParameterSpace& space, const TuningSpec& spec, const EvaluationBackend& backend,
         Shared& shared, std::vector<double> start_unit)
      : index_(index), space_(space), spec_(spec), backend_(backend), shared_(shared),
        start_unit_(std::move(start_unit)) {}

  std::vector<HistoryEntry> Run(int global_budget, int local_budget) {
    const int n = space_.size();
    const int k = spec_.algorithm.searches;
    nlopt::srand(spec_.seed * 1000003ULL + static_cast<unsigned long>(index_));
    std::vector<double> lb(static_cast<std::size_t>(n), 0.0), ub(static_cast<std::size_t>(n), 1.0);
    lb[0] = static_cast<double>(index_) / k;
    ub[0] = static_cast<double>(index_ + 1) / k;
    auto in_slab = [&](const std::vector<double>& u) {
      for (int i = 0; i < n; ++i) {
        if (u[static_cast<std::size_t>(i)] < lb[static_cast<std::size_t>(i)] ||
            u[static_cast<std::size_t>(i)] > ub[static_cast<std::size_t>(i)]) {
          return false;
        }
      }
      return true;
    };
    std::vector<double> x0(static_cast<std::size_t>(n));
    if (in_slab(start_unit_)) {
      x0 = start_unit_;
    } else if (spec_.algorithm.global == "none") {
      std::mt19937_64 rng(spec_.seed * 7919ULL + static_cast<unsigned long>(index_));
      std::uniform_real_distribution<double> uniform(0.0, 1.0);
      for (int i = 0; i < n; ++i) {
        const auto si = static_cast<std::size_t>(i);
        x0[si] = lb[si] + uniform(rng) * (ub[si] - lb[si]);
      }
    } else {
      for (int i = 0; i < n; ++i) x0[static_cast<std::size_t>(i)] = 0.5 * (lb[static_cast<std::size_t>(i)] + ub[static_cast<std::size_t>(i)]);
    }
    if (spec_.algorithm.global != "none" && global_budget > 0) {
      phase_ = "global";
      nlopt::opt opt(AlgorithmFromName(spec_.algorithm.global), static_cast<unsigned>(n));
      opt.set_lower_bounds(lb);
      opt.set_upper_bounds(ub);
      std::optional<nlopt::opt> local;
      if (spec_.algorithm.global == "GN_MLSL" || spec_.algorithm.global == "GN_MLSL_LDS") {
        local.emplace(AlgorithmFromName(spec_.algorithm.local), static_cast<unsigned>(n));
        local->set_xtol_abs(spec_.algorithm.local_xtol);
        local->set_initial_step(spec_.algorithm.local_initial_step / k);
        opt.set_local_optimizer(*local);
      }
      Optimize(opt, global_budget, AlgorithmSupportsConstraints(spec_.algorithm.global), x0);
      if (best_) x0 = best_u_;
    }
    if (spec_.algorithm.local != "none" && local_budget > 0 && !shared_.should_stop()) {
      phase_ = "local";
      nlopt::opt opt(AlgorithmFromName(spec_.algorithm.local), static_cast<unsigned>(n));
      opt.set_lower_bounds(std::vector<double>(static_cast<std::size_t>(n), 0.0));
      opt.set_upper_bounds(std::vector<double>(static_cast<std::size_t>(n), 1.0));
      opt.set_xtol_abs(spec_.algorithm.local_xtol);
      opt.set_initial_step(spec_.algorithm.local_initial_step);
      Optimize(opt, local_budget, AlgorithmSupportsConstraints(spec_.algorithm.local), x0);
    }
    return std::move(entries_);
  }

 private:
  void Optimize(nlopt::opt& opt, int budget, bool constrained, std::vector<double> x) {
    phase_budget_ = budget;
    phase_count_ = 0;
    use_constraints_ = constrained && !ConstraintNames(spec_.constraints).empty();
    opt.set_maxeval(budget);
    opt.set_min_objective(&Search::Objective, this);
    if (use_constraints_) {
      const std::size_t m = ConstraintNames(spec_.constraints).size();
      opt.add_inequality_mconstraint(&Search::Constraints, this, std::vector<double>(m, 0.0));
    }
    double f = 0.0;
    try {
      opt.optimize(x, f);
    } catch (const nlopt::forced_stop&) {
    } catch (const nlopt::roundoff_limited&) {
    } catch (const std::runtime_error&) {  // nlopt::FAILURE: the search ends, the history stays
    }
  }

  const EvaluationResult& EvaluateAt(unsigned n, const double* u) {
    std::vector<double> unit(u, u + n);
    if (last_ && unit == last_u_) return *last_;
    if (shared_.should_stop() || phase_count_ >= phase_budget_) throw nlopt::forced_stop();
    ++phase_count_;
    HistoryEntry entry;
    entry.phase = phase_;
    entry.search = index_;
    entry.step = static_cast<int>(entries_.size()) + 1;
    entry.result = backend_.Evaluate(space_.FromUnit(unit));
    entries_.push_back(std::move(entry));
    const EvaluationResult& r = entries_.back().result;
    shared_.Record(r);
    if (!best_ || Better(r, *best_)) {
      best_ = r;
      best_u_ = unit;
    }
    last_u_ = unit;
    last_ = r;
    return *last_;
  }

  static double Objective(unsigned n, const double* u, double* grad, void* data) {
    (void)grad;  // derivative-free algorithms only
    auto* self = static_cast<Search*>(data);
    const EvaluationResult& r = self->EvaluateAt(n, u);
    return self->use_constraints_ ? r.cost : r.penalized_cost;
  }

  static void Constraints(unsigned m, double* result, unsigned n, const double* u, double* grad, void* data) {
    (void)grad;
    auto* self = static_cast<Search*>(data);
    const EvaluationResult& r = self->EvaluateAt(n, u);
    for (unsigned i = 0; i < m; ++i) result[i] = r.constraints[i];
  }

  int index_;
  const ParameterSpace& space_;
  const TuningSpec& spec_;
  const EvaluationBackend& backend_;
  Shared& shared_;
  std::vector<double> start_unit_;
  std::vector<HistoryEntry> entries_;
  std::string phase_;
  int phase_budget_ = 0, phase_count_ = 0;
  bool use_constraints_ = false;
  std::optional<EvaluationResult> best_, last_;
  std::vector<double> best_u_, last_u_;
};

}  // namespace

int BestEntry(const std::vector<HistoryEntry>& history) {
  int best = -1;
  for (std::size_t i = 0; i < history.size(); ++i) {
    if (best < 0 || Better(history[i].result, history[static_cast<std::size_t>(best)].result)) best = static_cast<int>(i);
  }
  return best;
}

std::vector<std::pair<int, int>> SearchBudgets(const TuningSpec& spec) {
  const int k = spec.algorithm.searches;
  const int total = spec.budget.max_evaluations - 1;  // the start is one evaluation
  const bool global = spec.algorithm.global != "none", local = spec.algorithm.local != "none";
  std::vector<std::pair<int, int>> out;
  for (int s = 0; s < k; ++s) {
    const int b = total / k + (s < total % k ? 1 : 0);
    int g = global ? (local ? static_cast<int>(std::lround(b * spec.algorithm.global_fraction)) : b) : 0;
    if (global && local) g = std::clamp(g, std::min(1, b), std::max(0, b - 1));
    out.emplace_back(g, b - g);
  }
  return out;
}

TuningOutcome RunTuning(const ParameterSpace& space, const TuningSpec& spec, const std::vector<double>& start,
                        const EvaluationBackend& backend, const TunerOptions& options) {
  ValidateTuningSpec(spec);
  const auto t0 = Clock::now();
  Shared shared(options, spec.budget.max_evaluations, spec.budget.max_time_s);
  TuningOutcome out;
  out.threads = std::clamp(options.threads, 1, spec.algorithm.searches);  // threads that had a search

  HistoryEntry first;
  first.phase = "start";
  first.result = backend.Evaluate(start);
  shared.Record(first.result);
  out.history.push_back(first);

  const int k = spec.algorithm.searches;
  const std::vector<std::pair<int, int>> budgets = SearchBudgets(spec);
  const std::vector<double> start_unit = space.ToUnit(start);
  std::vector<std::vector<HistoryEntry>> results(static_cast<std::size_t>(k));
  std::atomic<int> next{0};
  std::exception_ptr error;
  std::mutex error_mutex;
  auto worker = [&] {
    for (int s = next++; s < k; s = next++) {
      try {
        Search search(s, space, spec, backend, shared, start_unit);
        results[static_cast<std::size_t>(s)] =
            search.Run(budgets[static_cast<std::size_t>(s)].first, budgets[static_cast<std::size_t>(s)].second);
      } catch (...) {
        std::lock_guard<std::mutex> lock(error_mutex);
        if (!error) error = std::current_exception();
      }
    }
  };
  const int threads = out.threads;
  if (threads <= 1) {
    worker();
  } else {
    std::vector<std::thread> pool;
    for (int i = 0; i < threads; ++i) pool.emplace_back(worker);
    for (std::thread& t : pool) t.join();
  }
  if (error) std::rethrow_exception(error);

  for (std::vector<HistoryEntry>& r : results) {
    for (HistoryEntry& e : r) out.history.push_back(std::move(e));
  }
  for (std::size_t i = 0; i < out.history.size(); ++i) out.history[i].evaluation = static_cast<int>(i) + 1;
  out.best = BestEntry(out.history);
  if (shared.interrupted()) {
    out.stop_reason = "interrupted";
  } else if (shared.timed_out()) {
    out.stop_reason = "time limit";
  } else if (static_cast<int>(out.history.size()) >= spec.budget.max_evaluations) {
    out.stop_reason = "budget";
  } else {
    out.stop_reason = "converged";
  }
  out.wall_time_s = std::chrono::duration<double>(Clock::now() - t0).count();
  return out;
}

}  // namespace rled::tuning
