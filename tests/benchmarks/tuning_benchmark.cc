// Tuning throughput: 1,000 evaluations of the paper's 8 s scenario (MODEL.md §4) through
// the tuner (GN_ISRES, which always uses its whole budget, 8 searches), on 1 thread and on
// 2 threads. Reported: wall time, evaluations per second, and on the 2-thread run the
// speedup over the 1-thread run of the same process ("speedup"; issue 5's target: ≥ 1.8
// on 2 cores, and 1,000 evaluations in under 30 s), and the CPU time per evaluation with
// its ratio ("cpu_efficiency"), which a loaded machine does not distort.
//
// RLED_BENCH_EVALS (default 1000) and RLED_BENCH_DURATION (s simulated, default 8) shrink
// the run; the ctest smoke run sets them small.

#include <benchmark/benchmark.h>

#include <time.h>

#include <chrono>
#include <cstdlib>

#include "rled/diagrams/scenario.h"
#include "rled/diagrams/tuning/evaluator.h"
#include "rled/diagrams/tuning/tuner.h"

namespace rled {
namespace {

int Evaluations() {
  const char* text = std::getenv("RLED_BENCH_EVALS");
  return text != nullptr ? std::atoi(text) : 1000;
}
double Duration() {
  const char* text = std::getenv("RLED_BENCH_DURATION");
  return text != nullptr ? std::atof(text) : 8.0;
}

double g_one_thread_s = 0.0;        // the 1-thread run's wall time, for the 2-thread run's speedup
double g_one_thread_cpu_eval = 0.0;  // its process CPU time per evaluation

double ProcessCpuSeconds() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

void BM_TuningEvaluations(benchmark::State& state) {
  const int threads = static_cast<int>(state.range(0));
  diagrams::Scenario scenario = diagrams::PaperScenario();
  scenario.duration_s = Duration();
  scenario.steady_from_s = std::min(scenario.steady_from_s, 0.5 * scenario.duration_s);
  tuning::TuningSpec spec = tuning::DefaultTuningSpec();
  // Around the paper's gains, so that every run is an ordinary one.
  spec.parameters = {{"controller.lambda", 8.0, 12.0, false},
                     {"controller.phi", 5e-3, 2e-2, true},
                     {"controller.gamma", 5e3, 2e4, true}};
  spec.algorithm.global = "GN_ISRES";
  spec.algorithm.local = "none";
  spec.algorithm.searches = 8;
  spec.budget.max_evaluations = Evaluations();
  const tuning::Evaluator evaluator(scenario, spec);
  const std::vector<double> start = evaluator.space().ValuesIn(scenario);
  tuning::TunerOptions options;
  options.threads = threads;
  double wall = 0.0, cpu = 0.0;
  int evaluations = 0, failed = 0;
  for (auto _ : state) {
    const auto t0 = std::chrono::steady_clock::now();
    const double c0 = ProcessCpuSeconds();
    const tuning::TuningOutcome out = tuning::RunTuning(evaluator.space(), spec, start, evaluator, options);
    wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    cpu = ProcessCpuSeconds() - c0;
    evaluations = static_cast<int>(out.history.size());
    failed = 0;
    for (const tuning::HistoryEntry& e : out.history) failed += e.result.failed;
  }
  const double cpu_per_eval = cpu / evaluations;
  if (threads == 1) {
    g_one_thread_s = wall;
    g_one_thread_cpu_eval = cpu_per_eval;
  }
  state.counters["evaluations"] = evaluations;
  // CPU time per evaluation, all threads: on a machine shared with other work the wall-time
  // speedup says little; cpu_efficiency = CPU per evaluation on 1 thread / on N threads
  // bounds the speedup on N free cores by N · cpu_efficiency.
  state.counters["cpu_s_per_eval"] = cpu_per_eval;
  state.counters["failed"] = failed;
  state.counters["wall_s"] = wall;
  state.counters["evals_per_s"] = evaluations / wall;
  if (threads > 1 && g_one_thread_s > 0) {
    state.counters["speedup"] = g_one_thread_s / wall;
    state.counters["cpu_efficiency"] = g_one_thread_cpu_eval / cpu_per_eval;
  }
}
BENCHMARK(BM_TuningEvaluations)->Arg(1)->Arg(2)->Iterations(1)->Unit(benchmark::kSecond)->UseRealTime();

}  // namespace
}  // namespace rled

BENCHMARK_MAIN();
