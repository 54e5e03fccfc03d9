#include "rled/systems/trajectories/operational_trajectory_source.h"

#include <memory>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "rled/framework/diagram.h"
#include "rled/framework/diagram_builder.h"
#include "rled/tests/support/allocation_counter.h"

namespace rled::trajectories {
namespace {

// Times in every segment of the paper path, at its joins, and outside it.
const double kTimes[] = {-0.5, 0.0, 0.8, 2.0, 2.9, 3.5, 5.0, 6.2, 7.0, 7.5, 8.0, 9.0};

class OperationalTrajectorySourceTest : public ::testing::Test {
 protected:
  OperationalTrajectorySource source_{"reference", PaperTrajectory()};
  // The math the block must reproduce, built separately.
  OperationalTrajectory math_ = PaperTrajectory();
  std::unique_ptr<Context> context_ = source_.CreateDefaultContext();
};

TEST_F(OperationalTrajectorySourceTest, HasFiveOutputsNoInputsAndNoState) {
  EXPECT_EQ(source_.get_name(), "reference");
  EXPECT_EQ(source_.num_input_ports(), 0);
  EXPECT_EQ(source_.num_continuous_states(), 0);
  EXPECT_EQ(source_.num_discrete_states(), 0);
  ASSERT_EQ(source_.num_output_ports(), 5);
  const char* names[] = {"position", "rotation", "twist", "acceleration", "jerk"};
  const int sizes[] = {3, 9, 6, 6, 6};
  for (int i = 0; i < 5; ++i) {
    EXPECT_EQ(source_.get_output_port(i).get_name(), names[i]);
    EXPECT_EQ(source_.get_output_port(i).size(), sizes[i]);
    EXPECT_EQ(&source_.GetOutputPort(names[i]), &source_.get_output_port(i));
  }
  EXPECT_EQ(&source_.get_position_output_port(), &source_.get_output_port(0));
  EXPECT_EQ(&source_.get_rotation_output_port(), &source_.get_output_port(1));
  EXPECT_EQ(&source_.get_twist_output_port(), &source_.get_output_port(2));
  EXPECT_EQ(&source_.get_acceleration_output_port(), &source_.get_output_port(3));
  EXPECT_EQ(&source_.get_jerk_output_port(), &source_.get_output_port(4));
  EXPECT_EQ(source_.trajectory().num_segments(), 4);
}

TEST_F(OperationalTrajectorySourceTest, OutputsEqualTheMathAtFixedTimes) {
  // No input is fixed: the outputs need none.
  for (double t : kTimes) {
    context_->SetTime(t);
    const TrajectorySample s = math_.Evaluate(t);
    EXPECT_EQ(source_.get_position_output_port().Eval(*context_), Eigen::VectorXd(s.position)) << t;
    EXPECT_EQ(source_.get_twist_output_port().Eval(*context_), Eigen::VectorXd(s.twist)) << t;
    EXPECT_EQ(source_.get_acceleration_output_port().Eval(*context_), Eigen::VectorXd(s.acceleration)) << t;
    EXPECT_EQ(source_.get_jerk_output_port().Eval(*context_), Eigen::VectorXd(s.jerk)) << t;
    const Eigen::VectorXd rotation = source_.get_rotation_output_port().Eval(*context_);
    EXPECT_EQ(Eigen::Map<const Eigen::Matrix3d>(rotation.data()), s.rotation) << t;
  }
}

// The outputs share one evaluation per time (kept per context): whatever port is asked
// first, and after the time moves on and back, each equals its own function bit for bit.
TEST_F(OperationalTrajectorySourceTest, SharedEvaluationGivesEachQuantityInAnyOrder) {
  for (int first = 0; first < 5; ++first) {
    for (double t : kTimes) {
      context_->SetTime(t);
      source_.get_output_port(first).Eval(*context_);
      context_->SetTime(t + 0.25);  // a different time in between must not leak
      source_.get_output_port((first + 1) % 5).Eval(*context_);
      context_->SetTime(t);
      EXPECT_EQ(source_.get_jerk_output_port().Eval(*context_), Eigen::VectorXd(math_.Jerk(t))) << t;
      EXPECT_EQ(source_.get_position_output_port().Eval(*context_), Eigen::VectorXd(math_.Position(t))) << t;
      EXPECT_EQ(source_.get_twist_output_port().Eval(*context_), Eigen::VectorXd(math_.Twist(t))) << t;
      EXPECT_EQ(source_.get_acceleration_output_port().Eval(*context_), Eigen::VectorXd(math_.Acceleration(t))) << t;
      const Eigen::VectorXd rotation = source_.get_rotation_output_port().Eval(*context_);
      EXPECT_EQ(Eigen::Map<const Eigen::Matrix3d>(rotation.data()), math_.Rotation(t)) << t;
    }
  }
}

TEST_F(OperationalTrajectorySourceTest, RotationIsColumnMajor) {
  context_->SetTime(3.3);
  const Eigen::Matrix3d R = math_.Rotation(3.3);
  const Eigen::VectorXd y = source_.get_rotation_output_port().Eval(*context_);
  // y = [x_d; y_d; z_d]: the columns one after the other.
  EXPECT_EQ(y.segment<3>(0), R.col(0));
  EXPECT_EQ(y.segment<3>(3), R.col(1));
  EXPECT_EQ(y.segment<3>(6), R.col(2));
  EXPECT_EQ(y[1], R(1, 0));
  EXPECT_EQ(y[3], R(0, 1));
}

TEST_F(OperationalTrajectorySourceTest, StartAndEndOfThePaperPath) {
  context_->SetTime(0.0);
  EXPECT_TRUE(source_.get_position_output_port().Eval(*context_).isApprox(Eigen::Vector3d(0.45, -0.15, 0.30), 0.0));
  context_->SetTime(8.0);
  EXPECT_TRUE(source_.get_position_output_port().Eval(*context_).isApprox(Eigen::Vector3d(0.35, 0.0, 0.25), 0.0));
  Eigen::VectorXd r0(9);
  r0 << 1, 0, 0, 0, -1, 0, 0, 0, -1;
  EXPECT_EQ(source_.get_rotation_output_port().Eval(*context_), r0);
  EXPECT_TRUE(source_.get_twist_output_port().Eval(*context_).isZero(0.0));
}

TEST_F(OperationalTrajectorySourceTest, CalcOutputAllocatesNothing) {
  Eigen::VectorXd position(3), rotation(9), twist(6), acceleration(6), jerk(6);
  double sink = 0.0;
  testing::ScopedAllocationCount allocations;
  for (double t : kTimes) {
    context_->SetTime(t);
    source_.CalcOutput(*context_, OperationalTrajectorySource::kPositionPort, position);
    source_.CalcOutput(*context_, OperationalTrajectorySource::kRotationPort, rotation);
    source_.CalcOutput(*context_, OperationalTrajectorySource::kTwistPort, twist);
    source_.CalcOutput(*context_, OperationalTrajectorySource::kAccelerationPort, acceleration);
    source_.CalcOutput(*context_, OperationalTrajectorySource::kJerkPort, jerk);
    sink += position.sum() + rotation.sum() + twist.sum() + acceleration.sum() + jerk.sum();
  }
  EXPECT_EQ(allocations.count(), 0u);
  EXPECT_TRUE(std::isfinite(sink));
}

TEST(OperationalTrajectorySourceInDiagram, BuildsWithNothingConnectedAndExportsItsOutputs) {
  // A source with no inputs needs no wiring; its outputs, depending on time only, can
  // feed a feedback loop without forming an algebraic loop.
  DiagramBuilder builder("reference_only");
  auto* source = builder.AddSystem<OperationalTrajectorySource>("reference", PaperTrajectory());
  for (int i = 0; i < source->num_output_ports(); ++i) builder.ExportOutput(source->get_output_port(i));
  auto diagram = builder.Build();
  EXPECT_EQ(diagram->num_input_ports(), 0);
  ASSERT_EQ(diagram->num_output_ports(), 5);
  auto context = diagram->CreateDefaultContext();
  context->SetTime(6.2);
  const TrajectorySample s = PaperTrajectory().Evaluate(6.2);
  EXPECT_EQ(diagram->get_output_port(0).Eval(*context), Eigen::VectorXd(s.position));
  EXPECT_EQ(diagram->get_output_port(2).Eval(*context), Eigen::VectorXd(s.twist));
  EXPECT_EQ(diagram->get_output_port(4).Eval(*context), Eigen::VectorXd(s.jerk));
}

}  // namespace
}  // namespace rled::trajectories
