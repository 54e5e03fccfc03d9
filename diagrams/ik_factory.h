#pragma once
/// The IK solver of the scenario's arm for the IK block (docs/robots.md, "Which IK"): the
/// analytic one when the arm has one, the numeric one otherwise. The one place that
/// decides, so that an analytic solver for another class of arm (an ortho-parallel arm
/// with a spherical wrist, a UR-class arm) is added here and every diagram gets it.

#include <memory>

#include "rled/diagrams/scenario.h"
#include "rled/systems/manipulator/chain.h"
#include "rled/systems/manipulator/ik_solver.h"

namespace rled::diagrams {

/// For `chain` (MakeRobot of the scenario's robot), tracking solution `ik_solution`: the
/// paper's model (robot.model "paper", no file, no chain of its own) gets
/// paper_arm::MakeInverseKinematics(); any other 6-joint chain OpwInverseKinematics when it
/// has an ortho-parallel base and a spherical wrist, else UrInverseKinematics when it is of
/// the UR class, else the numeric solver (manipulator::LevenbergMarquardtIkSolver, seeded by
/// the IK block with its unwrap reference). A chain of another size has no IK for an
/// operational path: std::invalid_argument naming the robot and its joints.
std::shared_ptr<const manipulator::IkSolver> MakeIkSolver(const Scenario& scenario, const manipulator::Chain& chain);

/// Whether the scenario's arm is the paper's built-in model, whose IK is the geometric method
/// of docs/model.md §1 (MakeIkSolver gives other arms' closed forms by their chain).
bool HasAnalyticIk(const Scenario& scenario);

}  // namespace rled::diagrams
