// Framework overhead: derivative evaluation of a diagram of N chained gain blocks,
// against the same arithmetic written by hand (the peer in this binary), and heap
// allocations per simulator step.
//
//   constant ─▶ gain_1 ─▶ gain_2 ─▶ … ─▶ gain_N ─▶ integrator (x' = u)
//
// Reported: ns per block per derivative evaluation (counter "ns_per_block") and the
// ratio to the hand-written loop ("vs_hand_written"). Both are measured in this
// thread's CPU time, so that other load on a shared machine does not enter them.

#include <benchmark/benchmark.h>

#include <time.h>

#include <memory>
#include <vector>

#include "rled/diagrams/pendulum_demo.h"
#include "rled/framework/diagram_builder.h"
#include "rled/framework/integrators/integrator_factory.h"
#include "rled/framework/primitives/constant_source.h"
#include "rled/framework/primitives/gain.h"
#include "rled/framework/primitives/vector_logger.h"
#include "rled/framework/simulator.h"
#include "rled/tests/framework/test_systems.h"
#include "rled/tests/support/allocation_counter.h"

namespace rled {
namespace {

// A chain of N blocks: rled::Gain (declared with a lambda), or a pass-through block
// declared with a member-function pointer, as a user's block would be.
enum class ChainBlock { kGain, kPassThrough };

std::unique_ptr<Diagram> MakeChain(ChainBlock kind, int num_gains, int width) {
  DiagramBuilder builder("chain");
  const OutputPort* previous =
      &builder.AddSystem<ConstantSource>("source", Eigen::VectorXd::Constant(width, 1.0))->get_output_port();
  for (int k = 0; k < num_gains; ++k) {
    const System* block = nullptr;
    if (kind == ChainBlock::kGain) {
      block = builder.AddSystem<Gain>("gain" + std::to_string(k), 1.0 + 1e-6 * k, width);
    } else {
      block = builder.AddSystem<testing::PassThrough>("pass" + std::to_string(k), width);
    }
    builder.Connect(*previous, block->get_input_port());
    previous = &block->get_output_port();
  }
  auto* integrator = builder.AddSystem<testing::TestIntegrator>("integrator", width);
  builder.Connect(*previous, integrator->get_input_port());
  return builder.Build();
}

double ThreadCpuNs() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return 1e9 * static_cast<double>(ts.tv_sec) + static_cast<double>(ts.tv_nsec);
}

// The same arithmetic as the chain, written by hand: what the framework costs on top.
double HandWrittenChainNs(int num_gains, int width) {
  std::vector<double> gains(static_cast<std::size_t>(num_gains));
  for (int k = 0; k < num_gains; ++k) gains[static_cast<std::size_t>(k)] = 1.0 + 1e-6 * k;
  Eigen::VectorXd value(width), xdot(width);
  const int reps = 200000;
  const double start = ThreadCpuNs();
  for (int r = 0; r < reps; ++r) {
    value.setConstant(1.0);
    benchmark::DoNotOptimize(value.data());
    for (int k = 0; k < num_gains; ++k) value *= gains[static_cast<std::size_t>(k)];
    xdot = value;
    benchmark::DoNotOptimize(xdot.data());
    benchmark::ClobberMemory();
  }
  return (ThreadCpuNs() - start) / reps;
}

void ChainDerivatives(benchmark::State& state, ChainBlock kind) {
  const int num_gains = static_cast<int>(state.range(0));
  const int width = static_cast<int>(state.range(1));
  auto diagram = MakeChain(kind, num_gains, width);
  auto context = diagram->CreateDefaultContext();
  Eigen::VectorXd xdot(diagram->num_continuous_states());
  const double start = ThreadCpuNs();
  for (auto _ : state) {
    diagram->CalcTimeDerivatives(*context, xdot);
    benchmark::DoNotOptimize(xdot.data());
  }
  const double ns_per_evaluation = (ThreadCpuNs() - start) / static_cast<double>(state.iterations());
  const double hand_ns = HandWrittenChainNs(num_gains, width);
  state.counters["ns_per_block"] = ns_per_evaluation / num_gains;
  state.counters["hand_written_ns"] = hand_ns;
  state.counters["vs_hand_written"] = ns_per_evaluation / hand_ns;
  state.SetLabel("blocks=" + std::to_string(num_gains) + " width=" + std::to_string(width));
}
void BM_GainChainDerivatives(benchmark::State& state) { ChainDerivatives(state, ChainBlock::kGain); }
void BM_PassThroughChainDerivatives(benchmark::State& state) { ChainDerivatives(state, ChainBlock::kPassThrough); }
BENCHMARK(BM_GainChainDerivatives)
    ->ArgsProduct({{1, 2, 4, 8, 16, 32, 64}, {1}})
    ->ArgsProduct({{64}, {6}})
    ->Unit(benchmark::kNanosecond);
BENCHMARK(BM_PassThroughChainDerivatives)->ArgsProduct({{3, 64}, {1, 6}})->Unit(benchmark::kNanosecond);

void BM_PendulumDemoStep(benchmark::State& state) {
  auto diagram = diagrams::BuildPendulumDemo({});
  Simulator simulator(*diagram);
  simulator.SetIntegrator(MakeIntegrator("rk4", {.step_size = 1e-3}));
  const auto& logger = dynamic_cast<const VectorLogger&>(diagram->GetSubsystemByName("logger"));
  logger.FindMutableLog(*diagram, &simulator.get_mutable_context()).Reserve(200000);
  simulator.Initialize();
  simulator.AdvanceTo(0.01);
  // Allocations over 2,000 steps after initialization (target: none).
  const long steps_before = simulator.get_statistics().steps;
  testing::ScopedAllocationCount allocations;
  simulator.AdvanceTo(2.01);
  const double allocations_per_step = static_cast<double>(allocations.count()) /
                                      static_cast<double>(simulator.get_statistics().steps - steps_before);
  double t = simulator.get_context().get_time();
  for (auto _ : state) {
    t += 1e-3;
    simulator.AdvanceTo(t);
  }
  state.counters["allocations_per_step"] = allocations_per_step;
}
BENCHMARK(BM_PendulumDemoStep)->Unit(benchmark::kNanosecond);

}  // namespace
}  // namespace rled

BENCHMARK_MAIN();
