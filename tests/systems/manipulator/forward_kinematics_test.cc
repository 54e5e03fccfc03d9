#include "rled/systems/manipulator/forward_kinematics.h"

#include <numbers>
#include <random>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "rled/systems/manipulator/denavit_hartenberg.h"
#include "rled/systems/manipulator/paper_arm.h"
#include "test_utilities.h"

namespace rled::manipulator {
namespace {

using ::testing::MatchesRegex;
constexpr double kPi = std::numbers::pi;

class PaperArmForwardKinematicsTest : public ::testing::Test {
 protected:
  Chain chain_ = paper_arm::MakeChain();
  Workspace<double> ws_{chain_};
};

// docs/model.md §1: q = [0, π/2, 0, 0, 0, 0] gives wrist centre (0.463, 0, 0.579) and tool
// point (0.756, 0, 0.579) with z6 = +x0.
TEST_F(PaperArmForwardKinematicsTest, CheckPoseOfModelMd) {
  JointVectord q(6);
  q << 0, kPi / 2, 0, 0, 0, 0;
  ForwardKinematics(chain_, ws_, q);
  EXPECT_TRUE(ws_.link_frames[3].p.isApprox(Eigen::Vector3d(0.463, 0, 0.579), 1e-14)) << ws_.link_frames[3].p;
  EXPECT_TRUE(ws_.link_frames[4].p.isApprox(Eigen::Vector3d(0.463, 0, 0.579), 1e-14));
  EXPECT_LT((ws_.tool_frame.p - Eigen::Vector3d(0.756, 0, 0.579)).norm(), 1e-14) << ws_.tool_frame.p;
  EXPECT_LT((ws_.tool_frame.R.col(2) - Eigen::Vector3d::UnitX()).norm(), 1e-14);
  // Frame 2 points along z0 (the upper arm is vertical), frame 3 at the elbow.
  EXPECT_LT((ws_.link_frames[1].p - Eigen::Vector3d(0, 0, 0.494)).norm(), 1e-14);
  EXPECT_LT((ws_.link_frames[2].p - Eigen::Vector3d(0, 0, 0.579)).norm(), 1e-14);
}

TEST_F(PaperArmForwardKinematicsTest, FramesAreTheProductOfTheDhTransforms) {
  std::mt19937 rng(1);
  const auto table = paper_arm::DhTable();
  for (int trial = 0; trial < 50; ++trial) {
    const JointVectord q = testing::RandomJointVector(rng, 6, kPi);
    ForwardKinematics(chain_, ws_, q);
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    for (int i = 0; i < 6; ++i) {
      T = T * StandardDhTransform(table[static_cast<size_t>(i)], q[i]);
      EXPECT_LT((T.matrix() - ws_.link_frames[static_cast<size_t>(i)].ToIsometry().matrix()).norm(), 1e-14);
      // z_{i−1} is joint i's axis.
      const Eigen::Vector3d z_previous =
          i == 0 ? Eigen::Vector3d::UnitZ() : Eigen::Vector3d(ws_.link_frames[static_cast<size_t>(i - 1)].R.col(2));
      EXPECT_LT((ws_.axis[static_cast<size_t>(i)] - z_previous).norm(), 1e-15);
    }
    EXPECT_LT((T.matrix() - ToolPose(chain_, ws_, q).matrix()).norm(), 1e-14);
  }
}

TEST_F(PaperArmForwardKinematicsTest, WrongSizeIsAnErrorNamingTheSizes) {
  JointVectord q = JointVectord::Zero(5);
  try {
    ForwardKinematics(chain_, ws_, q);
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), MatchesRegex("ForwardKinematics: q has size 5 but chain 'paper arm' has 6 joints"));
  }
}

TEST_F(PaperArmForwardKinematicsTest, NanIsAnErrorNamingTheJoint) {
  JointVectord q = JointVectord::Zero(6);
  q[2] = std::nan("");
  try {
    ForwardKinematics(chain_, ws_, q);
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), MatchesRegex("ForwardKinematics: q.2. .joint 3 'j3' of chain 'paper arm'. is nan"));
  }
}

TEST_F(PaperArmForwardKinematicsTest, WorkspaceOfAnotherChainIsAnError) {
  const Chain other = paper_arm::MakeChain();
  EXPECT_THROW(ForwardKinematics(other, ws_, JointVectord::Zero(6)), std::invalid_argument);
}

TEST(ModifiedDhForwardKinematicsTest, FramesAreTheProductOfTheCraigTransforms) {
  std::mt19937 rng(2);
  std::vector<DhJoint> table(5);
  for (size_t i = 0; i < table.size(); ++i) {
    table[i].dh = {.d = 0.1 * static_cast<double>(i), .a = 0.2 - 0.05 * static_cast<double>(i),
                   .alpha = 0.4 * static_cast<double>(i) - 0.7, .theta_offset = 0.1 * static_cast<double>(i)};
  }
  Eigen::Isometry3d tool = Eigen::Isometry3d::Identity();
  tool.translation() << 0.0, 0.0, 0.12;
  const Chain chain = ChainFromModifiedDh("craig", table, tool);
  Workspace<double> ws(chain);
  for (int trial = 0; trial < 20; ++trial) {
    const JointVectord q = testing::RandomJointVector(rng, 5, kPi);
    ForwardKinematics(chain, ws, q);
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    for (int i = 0; i < 5; ++i) {
      T = T * ModifiedDhTransform(table[static_cast<size_t>(i)].dh, q[i]);
      EXPECT_LT((T.matrix() - ws.link_frames[static_cast<size_t>(i)].ToIsometry().matrix()).norm(), 1e-14);
      // Craig: joint i turns about z_i of its own frame.
      EXPECT_LT((ws.axis[static_cast<size_t>(i)] - T.linear().col(2)).norm(), 1e-14);
    }
    EXPECT_LT(((T * tool).matrix() - ws.tool_frame.ToIsometry().matrix()).norm(), 1e-14);
  }
}

TEST(StandardDhForwardKinematicsTest, ThetaOffsetAddsToTheJointAngle) {
  std::vector<DhJoint> table(2);
  table[0].dh = {.d = 0.1, .a = 0.3, .alpha = 0.5, .theta_offset = 0.25};
  table[1].dh = {.d = -0.2, .a = 0.1, .alpha = -1.0, .theta_offset = -0.5};
  const Chain chain = ChainFromStandardDh("offsets", table);
  Workspace<double> ws(chain);
  JointVectord q(2);
  q << 0.7, -0.3;
  ForwardKinematics(chain, ws, q);
  DhParameters row0 = table[0].dh, row1 = table[1].dh;
  row0.theta_offset = row1.theta_offset = 0.0;
  const Eigen::Isometry3d expected = StandardDhTransform(row0, 0.95) * StandardDhTransform(row1, -0.8);
  EXPECT_LT((expected.matrix() - ws.tool_frame.ToIsometry().matrix()).norm(), 1e-14);
}

// ToolFrame (tool frame only) gives ForwardKinematics' tool frame, on the closed-form DH
// path (paper arm) and on the general path (general chain, modified DH, DH with offsets).
TEST(ToolFrameTest, EqualsTheToolFrameOfForwardKinematics) {
  std::mt19937 rng(3);
  std::vector<DhJoint> craig(5), offsets(3);
  for (size_t i = 0; i < craig.size(); ++i) {
    craig[i].dh = {.d = 0.1 * static_cast<double>(i), .a = 0.2, .alpha = 0.4 * static_cast<double>(i) - 0.7,
                   .theta_offset = 0.1};
  }
  for (size_t i = 0; i < offsets.size(); ++i) {
    offsets[i].dh = {.d = 0.1, .a = 0.3, .alpha = 0.5, .theta_offset = 0.25 * static_cast<double>(i)};
  }
  Eigen::Isometry3d tool = Eigen::Isometry3d::Identity();
  tool.translation() << 0.01, -0.02, 0.12;
  tool.linear() = testing::RandomRotation(rng);
  std::vector<Chain> chains = {paper_arm::MakeChain(), paper_arm::MakeChain().WithTool(tool),
                               testing::RandomGeneralChain(rng, 7), ChainFromModifiedDh("craig", craig, tool),
                               ChainFromStandardDh("offsets", offsets, tool)};
  const bool expected_z_axis_form[] = {true, true, false, false, false};
  // Craig's θ offsets turn the joint placements about x and z: not the z-axis joint form.
  const bool expected_z_axis_joint_form[] = {true, true, false, false, false};
  for (size_t c = 0; c < chains.size(); ++c) {
    const Chain& chain = chains[c];
    Workspace<double> full(chain), tool_only(chain);
    EXPECT_EQ(tool_only.z_axis_form, expected_z_axis_form[c]) << chain.name();
    EXPECT_EQ(tool_only.z_axis_joint_form, expected_z_axis_joint_form[c]) << chain.name();
    for (int trial = 0; trial < 50; ++trial) {
      const JointVectord q = testing::RandomJointVector(rng, chain.num_joints(), 3.5);
      ForwardKinematics(chain, full, q);
      const Placement<double>& T = ToolFrame(chain, tool_only, q);
      EXPECT_LT((T.R - full.tool_frame.R).cwiseAbs().maxCoeff(), 1e-15) << chain.name() << ", trial " << trial;
      EXPECT_LT((T.p - full.tool_frame.p).cwiseAbs().maxCoeff(), 1e-15) << chain.name() << ", trial " << trial;
    }
  }
}

// The closed-form DH path of ForwardKinematics gives the frames of the general path: the
// paper arm rebuilt in URDF form (each DH link transform as the next joint's placement)
// has the same joint frames, axes and tool frame but goes through the general code.
TEST(ForwardKinematicsPathsTest, DhClosedFormEqualsGeneralPath) {
  const Chain dh = paper_arm::MakeChain();
  std::vector<Segment> segments = dh.segments();
  for (size_t i = 0; i + 1 < segments.size(); ++i) {
    segments[i + 1].joint.placement = segments[i].link.frame_in_joint;
    segments[i].link.frame_in_joint = Eigen::Isometry3d::Identity();
  }
  const Eigen::Isometry3d tool = segments.back().link.frame_in_joint * dh.tool_in_last_link();
  segments.back().link.frame_in_joint = Eigen::Isometry3d::Identity();
  const Chain urdf("paper arm, URDF form", segments, tool);
  Workspace<double> ws_dh(dh), ws_urdf(urdf);
  ASSERT_TRUE(ws_dh.z_axis_form);
  ASSERT_FALSE(ws_urdf.z_axis_form);
  ASSERT_TRUE(ws_urdf.z_axis_joint_form);  // ToolFrame's closed form, on the URDF form's constants
  Workspace<double> tool_only(urdf);
  std::mt19937 rng(4);
  for (int trial = 0; trial < 100; ++trial) {
    const JointVectord q = testing::RandomJointVector(rng, 6, kPi);
    ForwardKinematics(dh, ws_dh, q);
    ForwardKinematics(urdf, ws_urdf, q);
    for (size_t i = 0; i < 6; ++i) {
      EXPECT_LT((ws_dh.joint_frames[i].R - ws_urdf.joint_frames[i].R).cwiseAbs().maxCoeff(), 1e-15);
      EXPECT_LT((ws_dh.joint_frames[i].p - ws_urdf.joint_frames[i].p).cwiseAbs().maxCoeff(), 1e-15);
      EXPECT_LT((ws_dh.axis[i] - ws_urdf.axis[i]).cwiseAbs().maxCoeff(), 1e-15);
    }
    EXPECT_LT((ws_dh.tool_frame.R - ws_urdf.tool_frame.R).cwiseAbs().maxCoeff(), 1e-15);
    EXPECT_LT((ws_dh.tool_frame.p - ws_urdf.tool_frame.p).cwiseAbs().maxCoeff(), 1e-15);
    const Placement<double>& T = ToolFrame(urdf, tool_only, q);
    EXPECT_LT((T.R - ws_urdf.tool_frame.R).cwiseAbs().maxCoeff(), 1e-15);
    EXPECT_LT((T.p - ws_urdf.tool_frame.p).cwiseAbs().maxCoeff(), 1e-15);
  }
}

// Every frame is the product of the segments' transforms, T(i−1, i)(q) = placement ·
// Trans(axis q) (or Rot(axis, q)) · frame_in_joint, built here with Eigen's Isometry3d,
// and ToolFrame gives ForwardKinematics' tool frame.
void ExpectFramesAreTheProductOfTheSegmentTransforms(const Chain& chain, std::mt19937& rng) {
  Workspace<double> ws(chain), tool_only(chain);
  for (int trial = 0; trial < 50; ++trial) {
    const JointVectord q = testing::RandomJointVector(rng, chain.num_joints(), 1.5);
    ForwardKinematics(chain, ws, q);
    Eigen::Isometry3d link = Eigen::Isometry3d::Identity();
    for (int i = 0; i < chain.num_joints(); ++i) {
      const Joint& joint = chain.joint(i);
      Eigen::Isometry3d motion = Eigen::Isometry3d::Identity();
      if (joint.type == JointType::kPrismatic) {
        motion.translation() = joint.axis * q[i];
      } else {
        motion.linear() = Eigen::AngleAxisd(q[i], joint.axis).toRotationMatrix();
      }
      const Eigen::Isometry3d joint_frame = link * joint.placement * motion;
      link = joint_frame * chain.link(i).frame_in_joint;
      const auto k = static_cast<size_t>(i);
      EXPECT_LT((ws.joint_frames[k].R - joint_frame.linear()).cwiseAbs().maxCoeff(), 1e-14) << chain.name();
      EXPECT_LT((ws.joint_frames[k].p - joint_frame.translation()).cwiseAbs().maxCoeff(), 1e-14) << chain.name();
      EXPECT_LT((ws.link_frames[k].p - link.translation()).cwiseAbs().maxCoeff(), 1e-14) << chain.name();
      EXPECT_LT((ws.axis[k] - joint_frame.linear() * joint.axis).cwiseAbs().maxCoeff(), 1e-14) << chain.name();
    }
    const Eigen::Isometry3d tool = link * chain.tool_in_last_link();
    EXPECT_LT((ws.tool_frame.ToIsometry().matrix() - tool.matrix()).cwiseAbs().maxCoeff(), 1e-14) << chain.name();
    const Placement<double>& T = ToolFrame(chain, tool_only, q);
    EXPECT_LT((T.R - ws.tool_frame.R).cwiseAbs().maxCoeff(), 1e-15) << chain.name() << ", trial " << trial;
    EXPECT_LT((T.p - ws.tool_frame.p).cwiseAbs().maxCoeff(), 1e-15) << chain.name() << ", trial " << trial;
  }
}

TEST(PrismaticForwardKinematicsTest, FramesAreTheProductOfTheSegmentTransforms) {
  std::mt19937 rng(5);
  const std::vector<Chain> chains = {testing::ScaraChain(), testing::CartesianChain(),
                                     testing::RandomGeneralChain(rng, 7, /*with_prismatic=*/true)};
  for (const Chain& chain : chains) {
    ASSERT_TRUE(chain.has_prismatic_joint()) << chain.name();
    EXPECT_FALSE(Workspace<double>(chain).z_axis_form) << chain.name();
    ExpectFramesAreTheProductOfTheSegmentTransforms(chain, rng);
  }
}

// Revolute joints about the coordinate axes and their opposites (the −z and −x axes of
// ROS-Industrial's URDFs, diagrams/robots/kr6r700.urdf) take the fast paths of each kind.
TEST(SignedAxisForwardKinematicsTest, FramesAreTheProductOfTheSegmentTransforms) {
  std::mt19937 rng(6);
  const Eigen::Vector3d axes[] = {-Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY(), -Eigen::Vector3d::UnitZ(),
                                  Eigen::Vector3d::UnitX(),  -Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitZ()};
  const AxisKind kinds[] = {AxisKind::kMinusX, AxisKind::kY,      AxisKind::kMinusZ,
                            AxisKind::kX,      AxisKind::kMinusY, AxisKind::kZ};
  std::uniform_real_distribution<double> offset(-0.3, 0.3);
  std::vector<Segment> segments(6);
  for (size_t i = 0; i < segments.size(); ++i) {
    segments[i].joint.name = "joint" + std::to_string(i + 1);
    segments[i].joint.axis = axes[i];
    segments[i].joint.placement.linear() = testing::RandomRotation(rng);
    segments[i].joint.placement.translation() << offset(rng), offset(rng), offset(rng);
  }
  const Chain chain("signed axes", segments);
  for (int i = 0; i < 6; ++i) EXPECT_EQ(chain.constants(i).axis_kind, kinds[i]) << "joint " << i;
  ExpectFramesAreTheProductOfTheSegmentTransforms(chain, rng);
}

// A prismatic joint moves the tool by q along its axis: on the Cartesian arm the tool point
// moves by exactly Δq along x0, y0 and the placed −z of the third joint.
TEST(PrismaticForwardKinematicsTest, CartesianArmTranslatesAlongItsAxes) {
  const Chain chain = testing::CartesianChain();
  Workspace<double> ws(chain);
  JointVectord q(6);
  q << 0.1, -0.2, 0.3, 0.4, -0.5, 0.6;
  const Eigen::Vector3d p0 = ToolPose(chain, ws, q).translation();
  const Eigen::Matrix3d R0 = ws.tool_frame.R;
  const Eigen::Vector3d z2 = -(chain.joint(2).placement.linear() * Eigen::Vector3d::UnitZ());
  const Eigen::Vector3d directions[] = {Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY(), z2};
  for (int i = 0; i < 3; ++i) {
    JointVectord moved = q;
    moved[i] += 0.25;
    const Eigen::Isometry3d T = ToolPose(chain, ws, moved);
    EXPECT_LT((T.translation() - p0 - 0.25 * directions[i]).norm(), 1e-15) << "joint " << i;
    EXPECT_EQ(T.linear(), R0) << "joint " << i;
  }
}

TEST(ToolFrameTest, WrongSizeAndNanAreErrors) {
  const Chain chain = paper_arm::MakeChain();
  Workspace<double> ws(chain);
  EXPECT_THAT([&] { ToolFrame(chain, ws, JointVectord::Zero(5)); },
              ::testing::ThrowsMessage<std::invalid_argument>(
                  MatchesRegex("ToolFrame: q has size 5 but chain 'paper arm' has 6 joints")));
  JointVectord q = JointVectord::Zero(6);
  q[2] = std::nan("");
  EXPECT_THAT([&] { ToolFrame(chain, ws, q); },
              ::testing::ThrowsMessage<std::invalid_argument>(MatchesRegex("ToolFrame: q\\[2\\] \\(joint 3.*\\) is nan")));
}

}  // namespace
}  // namespace rled::manipulator
