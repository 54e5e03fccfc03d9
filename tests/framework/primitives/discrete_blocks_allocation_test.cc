// No heap allocation in a simulation step after initialization (a project rule) for the
// sampled linear blocks: UnitDelay's shift and DiscreteStateSpace's products write into
// preallocated buffers.

#include <cmath>

#include <gtest/gtest.h>

#include "rled/framework/diagram.h"
#include "rled/framework/diagram_builder.h"
#include "rled/framework/primitives/discrete_state_space.h"
#include "rled/framework/primitives/discrete_transfer_function.h"
#include "rled/framework/primitives/time_function_source.h"
#include "rled/framework/primitives/unit_delay.h"
#include "rled/framework/primitives/vector_logger.h"
#include "rled/framework/simulator.h"
#include "rled/tests/support/allocation_counter.h"

namespace rled {
namespace {

TEST(DiscreteBlocksAllocation, NoAllocationPerStepAfterInitialization) {
  DiagramBuilder builder("sampled");
  auto* source = builder.AddSystem<TimeFunctionSource>(
      "f", 2, [](double t, Eigen::Ref<Eigen::VectorXd> y) { y << std::sin(t), std::cos(3.0 * t); });
  auto* delay = builder.AddSystem<UnitDelay>("delay", 4, 0.01, 2);
  // A 2-input, 3-state, 2-output system with feedthrough, then a 4th-order filter.
  Eigen::MatrixXd A(3, 3);
  A << 0.5, 0.1, 0.0, 0.0, 0.4, 0.2, 0.1, 0.0, 0.3;
  auto* ss = builder.AddSystem<DiscreteStateSpace>("ss", A, Eigen::MatrixXd::Ones(3, 2), Eigen::MatrixXd::Ones(2, 3),
                                                   Eigen::MatrixXd::Identity(2, 2), 0.01);
  Eigen::VectorXd num(3), den(5);
  num << 0.2, 0.1, 0.05;
  den << 1.0, -0.5, 0.2, -0.1, 0.05;
  auto* tf = builder.AddSystem(MakeDiscreteTransferFunction("tf", num, den, 0.02));
  auto* logger = builder.AddSystem<VectorLogger>("logger", 2, 0.01);
  auto* tf_logger = builder.AddSystem<VectorLogger>("tf_logger", 1, 0.01);
  builder.Connect(*source, *delay);
  builder.Connect(*delay, *ss);
  builder.Connect(*ss, *logger);
  auto* scalar = builder.AddSystem<TimeFunctionSource>(
      "g", 1, [](double t, Eigen::Ref<Eigen::VectorXd> y) { y[0] = std::sin(2.0 * t); });
  builder.Connect(*scalar, *tf);
  builder.Connect(*tf, *tf_logger);
  auto diagram = builder.Build();
  Simulator simulator(*diagram);
  logger->FindMutableLog(*diagram, &simulator.get_mutable_context()).Reserve(1000);
  tf_logger->FindMutableLog(*diagram, &simulator.get_mutable_context()).Reserve(1000);
  simulator.Initialize();
  simulator.AdvanceTo(0.1);  // warm up
  const long updates_before = simulator.get_statistics().discrete_updates;
  testing::ScopedAllocationCount allocations;
  simulator.AdvanceTo(5.0);
  const std::size_t count = allocations.count();
  ASSERT_GT(simulator.get_statistics().discrete_updates - updates_before, 400);
  EXPECT_EQ(count, 0u) << count << " allocations";
  if (!testing::CountsMalloc()) GTEST_SKIP() << "checked operator new only; " << testing::kMallocCountUnavailable;
}

}  // namespace
}  // namespace rled
