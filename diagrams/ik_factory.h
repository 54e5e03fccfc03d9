#pragma once
/// The IK solver of the scenario's arm for the IK block (docs/robots.md, "Which IK"): the
/// analytic one when the arm has one, the numeric one otherwise. The one place that
/// decides, so that an analytic solver for another class of arm (an ortho-parallel arm
/// with a spherical wrist, a UR-class arm) is added here and every diagram gets it.

#include <memory>
#include <utility>
#include <vector>

#include "rled/diagrams/scenario.h"
#include "rled/systems/manipulator/chain.h"
#include "rled/systems/manipulator/ik_solver.h"

namespace rled::diagrams {

/// The joints the IK block holds fixed for the scenario's arm: `ik.lock` resolved against
/// `chain` as (0-based index, value), a value not given taken from initial.q. None for a
/// 6-joint chain. Throws std::invalid_argument naming the key and the joint: an unknown
/// name, a joint given twice, no value and no initial.q, a value outside the joint's
/// limits, or a number of locked joints other than n − 6.
std::vector<std::pair<int, double>> LockedJoints(const Scenario& scenario, const manipulator::Chain& chain);

/// The chain the IK block's solver works on: `chain` with LockedJoints rigid (JointLock),
/// or `chain` itself when none is locked.
manipulator::Chain IkChain(const Scenario& scenario, const manipulator::Chain& chain);

/// For `chain` (MakeRobot of the scenario's robot), tracking solution `ik_solution`: the
/// paper's model (robot.model "paper", no file, no chain of its own) gets
/// paper_arm::MakeInverseKinematics(); any other arm's IK chain (IkChain: 6 joints, those
/// of `ik.lock` rigid for an arm of n > 6) OpwInverseKinematics when it has an
/// ortho-parallel base and a spherical wrist, else UrInverseKinematics when it is of the UR
/// class, else the numeric solver (manipulator::LevenbergMarquardtIkSolver, seeded by the IK
/// block with its unwrap reference). The solver's joints are the IK chain's. An arm of
/// fewer than 6 joints, or more without `ik.lock`, has no IK for an operational path:
/// std::invalid_argument naming the robot and its joints.
std::shared_ptr<const manipulator::IkSolver> MakeIkSolver(const Scenario& scenario, const manipulator::Chain& chain);

/// Whether the scenario's arm is the paper's built-in model, whose IK is the geometric method
/// of docs/model.md §1 (MakeIkSolver gives other arms' closed forms by their chain).
bool HasAnalyticIk(const Scenario& scenario);

}  // namespace rled::diagrams
