#include "rled/systems/manipulator/chain.h"

#include <cmath>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "rled/systems/manipulator/crba.h"
#include "rled/systems/manipulator/paper_arm.h"
#include "rled/systems/manipulator/workspace.h"
#include "test_utilities.h"

namespace rled::manipulator {
namespace {

using ::testing::HasSubstr;

std::vector<Segment> TwoSegments() {
  std::vector<Segment> segments(2);
  segments[0].joint.name = "shoulder";
  segments[1].joint.name = "elbow";
  segments[0].link.inertia.mass = 1.0;
  segments[1].link.inertia.mass = 2.0;
  segments[1].joint.placement.translation() << 0.3, 0.0, 0.0;
  return segments;
}

using testing::MessageOf;

TEST(ChainTest, AccessorsReturnTheSegmentsData) {
  auto segments = TwoSegments();
  segments[0].joint.lower_limit = -1.0;
  segments[0].joint.upper_limit = 2.0;
  segments[1].joint.rotor_inertia = 0.5;
  segments[1].joint.viscous_friction = 0.25;
  segments[1].joint.axis = Eigen::Vector3d(0.0, 0.0, 2.0);  // normalised by Chain
  const Chain chain("two", segments);
  EXPECT_EQ(chain.num_joints(), 2);
  EXPECT_EQ(chain.lower_limits()[0], -1.0);
  EXPECT_EQ(chain.upper_limits()[0], 2.0);
  EXPECT_EQ(chain.rotor_inertias()[1], 0.5);
  EXPECT_EQ(chain.viscous_frictions()[1], 0.25);
  EXPECT_EQ(chain.joint(1).axis, Eigen::Vector3d::UnitZ());
  EXPECT_EQ(chain.constants(1).axis_kind, AxisKind::kZ);
  EXPECT_EQ(chain.gravity(), Eigen::Vector3d(0, 0, -9.81));
  EXPECT_EQ(chain.JointLabel(1), "joint 2 'elbow' of chain 'two'");
  Eigen::Isometry3d tool = Eigen::Isometry3d::Identity();
  tool.translation() << 0, 0, 0.1;
  EXPECT_EQ(chain.WithTool(tool).tool_in_last_link().translation().z(), 0.1);
  EXPECT_EQ(chain.WithGravity(Eigen::Vector3d::Zero()).gravity(), Eigen::Vector3d::Zero());
}

// The motors' reflected rotor inertias N² J_m (docs/model.md §2.1) go on M's diagonal and
// nowhere else.
TEST(ChainTest, WithRotorInertiasReplacesThemAndAddsThemToTheMassMatrixDiagonal) {
  const Chain paper = paper_arm::MakeChain();
  JointVectord rotors(6);
  rotors << 0.5, 0.18, 0.0, 2e-3, 1e-3, 3.5;
  const Chain geared = paper.WithRotorInertias(rotors);
  EXPECT_EQ(geared.rotor_inertias(), rotors);
  EXPECT_EQ(geared.name(), paper.name());
  EXPECT_EQ(geared.gravity(), paper.gravity());
  EXPECT_EQ(geared.viscous_frictions(), paper.viscous_frictions());
  const Chain bare = paper.WithRotorInertias(JointVectord::Zero(6));
  Workspace<double> ws_geared(geared), ws_bare(bare);
  JointVectord q(6);
  q << 0.3, 1.2, -0.4, 0.5, 1.3, -0.2;
  const JointMatrixd M_geared = Crba(geared, ws_geared, q);
  const JointMatrixd M_bare = Crba(bare, ws_bare, q);
  const JointMatrixd difference = M_geared - M_bare;
  EXPECT_LT((difference - JointMatrixd(rotors.asDiagonal())).cwiseAbs().maxCoeff(), 1e-15 * (1.0 + M_geared.norm()));
  // The paper's MM are (1.7, 1.7, 0.2, 0.2, 0.2, 0.2): its own chain is the bare one plus them.
  EXPECT_EQ(paper.WithRotorInertias(paper.rotor_inertias()).rotor_inertias(), paper.rotor_inertias());
  Workspace<double> ws_paper(paper);
  EXPECT_NEAR(M_bare(0, 0) + 1.7, Crba(paper, ws_paper, q)(0, 0), 1e-14);
}

TEST(ChainTest, WithRotorInertiasNamesTheChainOrTheJoint) {
  const Chain chain("two", TwoSegments());
  EXPECT_THAT(MessageOf([&] { (void)chain.WithRotorInertias(JointVectord::Zero(3)); }),
              ::testing::MatchesRegex("Chain 'two': WithRotorInertias: 3 rotor inertias for 2 joints"));
  JointVectord bad(2);
  bad << 0.1, -0.2;
  EXPECT_THAT(MessageOf([&] { (void)chain.WithRotorInertias(bad); }),
              ::testing::ContainsRegex("joint 2 'elbow' of chain 'two': rotor inertia -0.2.* must be finite and >= 0"));
}

TEST(ChainTest, MisuseNamesTheJointAndTheValue) {
  {
    auto s = TwoSegments();
    s[1].joint.axis.setZero();
    EXPECT_THAT(MessageOf([&] { Chain("two", s); }), HasSubstr("joint 2 'elbow' of chain 'two': axis has norm 0"));
  }
  {
    auto s = TwoSegments();
    s[0].link.inertia.mass = -1.0;
    EXPECT_THAT(MessageOf([&] { Chain("two", s); }), HasSubstr("joint 1 'shoulder' of chain 'two': mass -1 kg"));
  }
  {
    // A prismatic joint's limits are in m, its reflected inertia in kg, its friction in N·s/m.
    auto s = TwoSegments();
    s[1].joint.type = JointType::kPrismatic;
    s[1].joint.lower_limit = 0.5;
    s[1].joint.upper_limit = 0.25;
    EXPECT_THAT(MessageOf([&] { Chain("two", s); }),
                HasSubstr("joint 2 'elbow' of chain 'two': limits [0.5, 0.25] m are not an interval"));
    s[1].joint.upper_limit = 1.0;
    s[1].joint.rotor_inertia = -1.0;
    EXPECT_THAT(MessageOf([&] { Chain("two", s); }),
                HasSubstr("joint 2 'elbow' of chain 'two': rotor inertia -1 kg must be"));
    s[1].joint.rotor_inertia = 1.0;
    s[1].joint.viscous_friction = -2.0;
    EXPECT_THAT(MessageOf([&] { Chain("two", s); }),
                HasSubstr("joint 2 'elbow' of chain 'two': viscous friction -2 N·s/m must be"));
  }
  {
    auto s = TwoSegments();
    s[0].joint.velocity_limit = 0.0;
    EXPECT_THAT(MessageOf([&] { Chain("two", s); }), HasSubstr("joint 1 'shoulder' of chain 'two': velocity limit 0"));
    s[0].joint.velocity_limit = 3.0;
    s[0].joint.effort_limit = std::nan("");
    EXPECT_THAT(MessageOf([&] { Chain("two", s); }), HasSubstr("joint 1 'shoulder' of chain 'two': effort limit nan"));
  }
  {
    auto s = TwoSegments();
    s[1].joint.lower_limit = 1.0;
    s[1].joint.upper_limit = 0.0;
    EXPECT_THAT(MessageOf([&] { Chain("two", s); }), HasSubstr("joint 2 'elbow' of chain 'two': limits [1, 0] rad"));
  }
  {
    auto s = TwoSegments();
    s[1].joint.placement.linear()(0, 0) = 1.1;
    EXPECT_THAT(MessageOf([&] { Chain("two", s); }),
                HasSubstr("joint 2 'elbow' of chain 'two': placement: rotation is not orthonormal"));
  }
  {
    auto s = TwoSegments();
    s[0].link.inertia.inertia_about_com = Eigen::Vector3d(1.0, -2.0, 1.0).asDiagonal();
    EXPECT_THAT(MessageOf([&] { Chain("two", s); }), HasSubstr("positive semi-definite"));
  }
  {
    auto s = TwoSegments();
    s[0].joint.rotor_inertia = std::nan("");
    EXPECT_THAT(MessageOf([&] { Chain("two", s); }), HasSubstr("rotor inertia nan"));
  }
  EXPECT_THAT(MessageOf([&] { Chain("none", {}); }), HasSubstr("Chain 'none': has 0 joints"));
  EXPECT_THAT(MessageOf([&] { Chain("many", std::vector<Segment>(kMaxJoints + 1)); }), HasSubstr("has 13 joints"));
}

TEST(ChainTest, TheJointTypeIsDecidedOnce) {
  auto s = TwoSegments();
  EXPECT_FALSE(Chain("two", s).has_prismatic_joint());
  EXPECT_FALSE(Chain("two", s).constants(1).prismatic);
  s[1].joint.type = JointType::kPrismatic;
  const Chain chain("two", s);
  EXPECT_TRUE(chain.has_prismatic_joint());
  EXPECT_FALSE(chain.constants(0).prismatic);
  EXPECT_TRUE(chain.constants(1).prismatic);
  EXPECT_STREQ(ToString(chain.joint(1).type), "prismatic");
}

TEST(ChainTest, InertiaIsCarriedIntoTheJointFrame) {
  auto s = TwoSegments();
  s[0].link.frame_in_joint.translation() << 0.0, 0.5, 0.0;
  s[0].link.frame_in_joint.linear() = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  s[0].link.inertia.center_of_mass << 0.1, 0.0, 0.0;
  s[0].link.inertia.inertia_about_com = Eigen::Vector3d(1.0, 2.0, 3.0).asDiagonal();
  const Chain chain("two", s);
  const JointConstants& c = chain.constants(0);
  EXPECT_LT((c.com_in_joint - Eigen::Vector3d(0.0, 0.6, 0.0)).norm(), 1e-15);
  EXPECT_LT((c.inertia_about_com_in_joint - Eigen::Matrix3d(Eigen::Vector3d(2.0, 1.0, 3.0).asDiagonal())).norm(),
            1e-15);
}

}  // namespace
}  // namespace rled::manipulator
