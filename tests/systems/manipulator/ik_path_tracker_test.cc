#include "rled/systems/manipulator/ik_path_tracker.h"

#include <numbers>

#include <gtest/gtest.h>

#include "rled/systems/manipulator/forward_kinematics.h"
#include "rled/systems/manipulator/paper_arm.h"

namespace rled::manipulator {
namespace {

constexpr double kPi = std::numbers::pi;

class IkPathTrackerTest : public ::testing::Test {
 protected:
  Chain chain_ = paper_arm::MakeChain();
  Workspace<double> ws_{chain_};
  Eigen::Isometry3d Fk(const Vector6d& q) { return ToolPose(chain_, ws_, JointVectord(q)); }
};

// One and a half turns about the base with q4, q6 spinning too: the tracked solution 2
// stays continuous (no 2π jumps) and follows the generating motion, unwrapped beyond ±π.
TEST_F(IkPathTrackerTest, KeepsTheSolutionAndUnwrapsAcrossPi) {
  IkPathTracker tracker(paper_arm::MakeInverseKinematics(), 2);
  const int samples = 600;
  Vector6d previous = Vector6d::Zero();
  for (int k = 0; k <= samples; ++k) {
    const double s = static_cast<double>(k) / samples;
    Vector6d q;
    q << -2.0 + 3 * kPi * s, 0.8 + 0.2 * std::sin(4 * s), -0.4, 2.5 + 2 * kPi * s, -1.3, -3.0 - 2 * kPi * s;
    const IkTrackingResult result = tracker.Track(Fk(q));
    ASSERT_TRUE(result.has_solution) << result.ik.reason();
    if (k > 0) {
      EXPECT_LT((result.q - previous).cwiseAbs().maxCoeff(), 0.1) << "jump at sample " << k;
    }
    EXPECT_LT(result.q[4], 0.0);  // solution 2: wrist −
    // The generating motion, as q; the first sample is wrapped, so compare up to that shift.
    if (k == samples) {
      EXPECT_NEAR(result.q[0], WrapAngle(-2.0) + 3 * kPi, 1e-9);
      EXPECT_NEAR(result.q[3], WrapAngle(2.5) + 2 * kPi, 1e-9);
      EXPECT_NEAR(result.q[5], WrapAngle(-3.0) - 2 * kPi, 1e-9);
    }
    previous = result.q;
  }
}

TEST_F(IkPathTrackerTest, UnreachableSampleKeepsThePreviousState) {
  IkPathTracker tracker(paper_arm::MakeInverseKinematics(), 2);
  Vector6d q;
  q << 0.3, 0.9, -0.5, 0.4, -1.0, 0.2;
  const IkTrackingResult first = tracker.Track(Fk(q));
  ASSERT_TRUE(first.has_solution);
  Eigen::Isometry3d far = Eigen::Isometry3d::Identity();
  far.translation() << 3.0, 0.0, 0.0;
  const IkTrackingResult second = tracker.Track(far);
  EXPECT_FALSE(second.has_solution);
  EXPECT_EQ(second.ik.status, IkStatus::kUnreachable);
  EXPECT_EQ(second.q, first.q);
  EXPECT_EQ(*tracker.previous(), first.q);
}

// Through the wrist singularity q5 = 0 the free joint q4 keeps its previous value.
TEST_F(IkPathTrackerTest, SingularSampleKeepsTheFreeJoint) {
  IkPathTracker tracker(paper_arm::MakeInverseKinematics(), 1);
  Vector6d q;
  q << 0.3, 0.9, -0.5, 0.7, 0.2, 0.1;
  ASSERT_TRUE(tracker.Track(Fk(q)).has_solution);
  q[4] = 0.0;
  const IkTrackingResult singular = tracker.Track(Fk(q));
  EXPECT_EQ(singular.ik.status, IkStatus::kSingularWrist);
  ASSERT_TRUE(singular.has_solution);
  EXPECT_NEAR(singular.q[3], 0.7, 1e-9);
  EXPECT_NEAR(singular.q[5], 0.1, 1e-9);
}

TEST(IkPathTrackerConstructionTest, SolutionNumberOutOfRangeIsAnError) {
  EXPECT_THROW(IkPathTracker(paper_arm::MakeInverseKinematics(), 0), std::out_of_range);
}

}  // namespace
}  // namespace rled::manipulator
