#include "rled/diagrams/ik_factory.h"

#include <stdexcept>
#include <string>

#include "rled/systems/manipulator/opw_inverse_kinematics.h"
#include "rled/systems/manipulator/paper_arm.h"
#include "rled/systems/manipulator/ur_inverse_kinematics.h"

namespace rled::diagrams {

bool HasAnalyticIk(const Scenario& scenario) {
  const RobotSpec& robot = scenario.robot;
  return !robot.chain && robot.file.empty() && robot.model == "paper";
}

std::shared_ptr<const manipulator::IkSolver> MakeIkSolver(const Scenario& scenario, const manipulator::Chain& chain) {
  if (HasAnalyticIk(scenario)) {
    return std::make_shared<manipulator::AnalyticIkSolver<manipulator::GeometricInverseKinematics>>(
        manipulator::paper_arm::MakeInverseKinematics(), scenario.ik_solution, "GeometricInverseKinematics");
  }
  // Another arm gets the closed form of its class when it has one: the solvers' constructors
  // derive their parameters from the chain and refuse a chain outside their class, so
  // trying them in turn is the test (an ortho-parallel base with a spherical wrist, then
  // three parallel axes; docs/manipulator.md).
  if (chain.num_joints() == 6) {
    try {
      return std::make_shared<manipulator::AnalyticIkSolver<manipulator::OpwInverseKinematics>>(
          manipulator::OpwInverseKinematics(chain), scenario.ik_solution, "OpwInverseKinematics");
    } catch (const std::invalid_argument&) {
    }
    try {
      return std::make_shared<manipulator::AnalyticIkSolver<manipulator::UrInverseKinematics>>(
          manipulator::UrInverseKinematics(chain), scenario.ik_solution, "UrInverseKinematics");
    } catch (const std::invalid_argument&) {
    }
  }
  if (chain.num_joints() != 6) {
    throw std::invalid_argument("scenario: robot '" + chain.name() + "' has " + std::to_string(chain.num_joints()) +
                                " joints: an operational path needs 6 (redundancy resolution is not supported yet);"
                                " give a joint-space path (trajectory.kind: joint)");
  }
  return std::make_shared<manipulator::LevenbergMarquardtIkSolver>(chain);
}

}  // namespace rled::diagrams
