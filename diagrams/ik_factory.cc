#include "rled/diagrams/ik_factory.h"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "rled/framework/number_format.h"
#include "rled/systems/manipulator/joint_lock.h"
#include "rled/systems/manipulator/opw_inverse_kinematics.h"
#include "rled/systems/manipulator/paper_arm.h"
#include "rled/systems/manipulator/ur_inverse_kinematics.h"

namespace rled::diagrams {

bool HasAnalyticIk(const Scenario& scenario) {
  const RobotSpec& robot = scenario.robot;
  return !robot.chain && robot.file.empty() && robot.model == "paper";
}

std::vector<std::pair<int, double>> LockedJoints(const Scenario& scenario, const manipulator::Chain& chain) {
  const int n = chain.num_joints();
  std::vector<std::pair<int, double>> out;
  for (const LockedJointSpec& spec : scenario.ik_lock) {
    const std::string key = "scenario: ik.lock: joint '" + spec.joint + "'";
    int index = -1;
    for (int i = 0; i < n; ++i) {
      if (chain.joint(i).name == spec.joint) index = i;
    }
    if (index < 0) throw std::invalid_argument(key + ": robot '" + chain.name() + "' has no joint of that name");
    for (const auto& [other, value] : out) {
      if (other == index) throw std::invalid_argument(key + ": given twice");
    }
    double value = 0.0;
    if (spec.value) {
      value = *spec.value;
    } else if (scenario.initial.q && scenario.initial.q->size() == n) {
      value = (*scenario.initial.q)[index];
    } else {
      throw std::invalid_argument(key + ": no value, and no initial.q to take it from: give one (ik: {lock: {" +
                                  spec.joint + ": 0.0}}) or initial.q");
    }
    const manipulator::Joint& joint = chain.joint(index);
    if (!(value >= joint.lower_limit && value <= joint.upper_limit)) {
      throw std::invalid_argument(key + ": the value " + FormatNumber(value) + " is outside the joint's limits [" +
                                  FormatNumber(joint.lower_limit) + ", " + FormatNumber(joint.upper_limit) + "]");
    }
    out.emplace_back(index, value);
  }
  if (!out.empty() && static_cast<int>(out.size()) != n - 6) {
    throw std::invalid_argument("scenario: ik.lock: robot '" + chain.name() + "' has " + std::to_string(n) +
                                " joints: " +
                                (n <= 6 ? std::string("only an arm of more than 6 locks joints")
                                        : "lock n - 6 = " + std::to_string(n - 6) + " of them, got " +
                                              std::to_string(out.size())));
  }
  return out;
}

manipulator::Chain IkChain(const Scenario& scenario, const manipulator::Chain& chain) {
  const std::vector<std::pair<int, double>> locked = LockedJoints(scenario, chain);
  return locked.empty() ? chain : manipulator::LockJoints(chain, locked);
}

std::shared_ptr<const manipulator::IkSolver> MakeIkSolver(const Scenario& scenario, const manipulator::Chain& arm) {
  if (HasAnalyticIk(scenario)) {
    return std::make_shared<manipulator::AnalyticIkSolver<manipulator::GeometricInverseKinematics>>(
        manipulator::paper_arm::MakeInverseKinematics(), scenario.ik_solution, "GeometricInverseKinematics");
  }
  // Another arm gets the closed form of its class when it has one: the solvers' constructors
  // derive their parameters from the chain and refuse a chain outside their class, so
  // trying them in turn is the test (an ortho-parallel base with a spherical wrist, then
  // three parallel axes; docs/manipulator.md). A redundant arm's are tried on its chain with
  // the locked joints rigid.
  if (arm.num_joints() > 6 && scenario.ik_lock.empty()) {
    throw std::invalid_argument("scenario: robot '" + arm.name() + "' has " + std::to_string(arm.num_joints()) +
                                " joints: an operational path needs 6 free ones: lock " +
                                std::to_string(arm.num_joints() - 6) + " (ik.lock, e.g. ik: {lock: [" +
                                arm.joint(std::min(2, arm.num_joints() - 1)).name + (arm.num_joints() > 7 ? ", …" : "") +
                                "]}; docs/robots.md, \"Redundant arms\", on which to choose), or give a joint-space path"
                                " (trajectory.kind: joint)");
  }
  const manipulator::Chain chain = IkChain(scenario, arm);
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
                                " joints: an operational path needs 6 (or more, n - 6 of them locked by ik.lock);"
                                " give a joint-space path (trajectory.kind: joint)");
  }
  return std::make_shared<manipulator::LevenbergMarquardtIkSolver>(chain);
}

}  // namespace rled::diagrams
