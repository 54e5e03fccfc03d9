#include "rled/diagrams/reference_diagram.h"

#include <optional>
#include <stdexcept>
#include <string>
#include <utility>

#include "rled/framework/diagram_builder.h"
#include "rled/framework/leaf_system.h"
#include "rled/framework/primitives/adder.h"
#include "rled/framework/primitives/constant_source.h"
#include "rled/framework/primitives/multiplexer.h"
#include "rled/framework/primitives/saturation.h"
#include "rled/framework/primitives/zero_order_hold.h"
#include "rled/systems/controllers/computed_torque_controller.h"
#include "rled/systems/controllers/pid_voltage_controller.h"
#include "rled/systems/controllers/sliding_mode_law.h"
#include "rled/systems/disturbances/band_limited_noise_source.h"
#include "rled/systems/disturbances/sinusoid_source.h"
#include "rled/diagrams/ik_factory.h"
#include "rled/diagrams/robot.h"
#include "rled/systems/manipulator/forward_kinematics.h"
#include "rled/systems/manipulator/joint_lock.h"
#include "rled/systems/manipulator/paper_arm.h"
#include "rled/systems/manipulator/workspace.h"

namespace rled::diagrams {
namespace {

std::vector<std::string> LogColumns(int num_joints) {
  std::vector<std::string> names;
  auto add = [&](const std::string& base, int n) {
    for (int j = 1; j <= n; ++j) names.push_back(base + "_" + std::to_string(j));
  };
  add("q", num_joints);
  add("qdot", num_joints);
  add("q_d", num_joints);
  add("qdot_d", num_joints);
  add("s", num_joints);
  names.push_back("beta_hat");
  add("v", num_joints);
  add("i", num_joints);
  for (const char* name : {"p_d_x", "p_d_y", "p_d_z"}) names.push_back(name);
  add("R_d", 9);
  for (const char* name : {"p_x", "p_y", "p_z"}) names.push_back(name);
  add("R", 9);
  return names;
}

// The sinusoid of `spec`, plus its band-limited noise when enabled; returns the port
// that carries the sum.
const OutputPort& AddDisturbance(DiagramBuilder& builder, const std::string& name, const DisturbanceSpec& spec) {
  auto* sinusoid = builder.AddSystem<disturbances::SinusoidSource>(name, spec.amplitude, spec.frequency);
  if (!spec.noise) return sinusoid->get_value_output_port();
  auto* noise = builder.AddSystem<disturbances::BandLimitedNoiseSource>(name + "_noise", spec.noise_options);
  auto* sum = builder.AddSystem<Adder>(name + "_total", 2, static_cast<int>(spec.amplitude.size()));
  builder.Connect(sinusoid->get_value_output_port(), sum->get_input_port(0));
  builder.Connect(noise->get_value_output_port(), sum->get_input_port(1));
  return sum->get_output_port();
}

// s = ë + 2λė + λ²e of the arm's motion against the reference (docs/model.md §3), for the
// baseline controllers, which compute no s themselves.
//
//              ┌───────────────────┐
//   q       ─▶ │                   │
//   qdot    ─▶ │                   │
//   qddot   ─▶ │  SlidingVariable  │ ─▶ s   (depends on every input)
//   q_d     ─▶ │    (no state)     │
//   qdot_d  ─▶ │                   │
//   qddot_d ─▶ │                   │
//              └───────────────────┘
class SlidingVariable final : public LeafSystem {
 public:
  SlidingVariable(std::string name, int n, double lambda) : LeafSystem(std::move(name)), lambda_(lambda) {
    for (const char* port : {"q", "qdot", "qddot", "q_d", "qdot_d", "qddot_d"}) DeclareInputPort(port, n);
    DeclareOutputPort("s", n, &SlidingVariable::CalcS, PortDependencies::AllInputs());
  }

 private:
  void CalcS(const Context& context, Eigen::Ref<Eigen::VectorXd> s) const {
    const controllers::TrackingError error = controllers::ComputeTrackingError(
        get_input_port(0).Eval(context), get_input_port(1).Eval(context), get_input_port(2).Eval(context),
        get_input_port(3).Eval(context), get_input_port(4).Eval(context), get_input_port(5).Eval(context));
    s = controllers::SlidingSurface(error, lambda_);
  }

  double lambda_;
};

// The tool pose of the desired joint angles (a joint-space path's p_Ed, R_Ed), so that the
// end-effector errors of any arm are reported as for an operational path.
//
//              ┌───────────────────┐ ─▶ position (3)
//   q_d     ─▶ │  DesiredToolPose  │
//              └───────────────────┘ ─▶ rotation (9, column-major)
class DesiredToolPose final : public LeafSystem {
 public:
  DesiredToolPose(std::string name, manipulator::Chain chain) : LeafSystem(std::move(name)), chain_(std::move(chain)) {
    DeclareInputPort("q_d", chain_.num_joints());
    DeclareOutputPort("position", 3, &DesiredToolPose::CalcPosition, PortDependencies::AllInputs());
    DeclareOutputPort("rotation", 9, &DesiredToolPose::CalcRotation, PortDependencies::AllInputs());
    workspace_record_ = DeclareRecord(manipulator::Workspace<double>(chain_));
  }

 private:
  const manipulator::Placement<double>& Pose(const Context& context) const {
    auto& ws = context.get_mutable_record<manipulator::Workspace<double>>(workspace_record_);
    return manipulator::ToolFrame(chain_, ws, get_input_port(0).Eval(context));
  }
  void CalcPosition(const Context& context, Eigen::Ref<Eigen::VectorXd> y) const { y = Pose(context).p; }
  void CalcRotation(const Context& context, Eigen::Ref<Eigen::VectorXd> y) const {
    Eigen::Map<Eigen::Matrix3d>(y.data()) = Pose(context).R;
  }

  manipulator::Chain chain_;
  int workspace_record_ = -1;
};

}  // namespace

manipulator::Chain MakeRobot(const Scenario& scenario) {
  try {
    // Robot files carry the links; the rotor inertias come from the motors, reflected
    // through the gears: N² J_m on M's diagonal (docs/model.md §2). For the paper's arm
    // this is its MM (N = 1, J_m = MM).
    const manipulator::Chain chain = MakeRobot(scenario.robot);
    if (scenario.motors.J_m.size() != chain.num_joints() || scenario.motors.N.size() != chain.num_joints()) {
      throw std::invalid_argument("motors.J_m and motors.N have " + std::to_string(scenario.motors.J_m.size()) +
                                  " and " + std::to_string(scenario.motors.N.size()) + " entries; robot '" +
                                  chain.name() + "' has " + std::to_string(chain.num_joints()) + " joints");
    }
    return chain.WithRotorInertias(actuators::ReflectedRotorInertias(scenario.motors));
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(std::string("scenario: ") + e.what());
  }
}

manipulator::Chain MakePlantRobot(const Scenario& scenario) {
  const manipulator::Chain model = MakeRobot(scenario);
  const Eigen::VectorXd& scale = scenario.plant.link_mass_scale;
  if (scale.size() != model.num_joints()) {
    throw std::invalid_argument("scenario: plant.link_mass_scale has " + std::to_string(scale.size()) +
                                " entries; the robot has " + std::to_string(model.num_joints()) + " links");
  }
  if (scale.isOnes(0.0)) return model;
  std::vector<manipulator::Segment> segments = model.segments();
  for (std::size_t i = 0; i < segments.size(); ++i) {
    manipulator::LinkInertia& inertia = segments[i].link.inertia;
    const double factor = scale[static_cast<Eigen::Index>(i)];
    inertia.mass *= factor;
    inertia.inertia_about_com *= factor;
  }
  return manipulator::Chain(model.name(), std::move(segments), model.tool_in_last_link(), model.gravity());
}

actuators::DcMotorParameters PlantMotors(const Scenario& scenario) {
  actuators::DcMotorParameters plant = scenario.motors;
  const PlantSpec& p = scenario.plant;
  const Eigen::Index n = plant.R.size();
  for (const auto& [name, factor] : {std::pair{"motor_R_scale", &p.motor_R_scale}, std::pair{"motor_L_scale", &p.motor_L_scale},
                                     std::pair{"motor_K_t_scale", &p.motor_K_t_scale}}) {
    if (factor->size() != n) {
      throw std::invalid_argument(std::string("scenario: plant.") + name + " has " + std::to_string(factor->size()) +
                                  " entries; the motors have " + std::to_string(n));
    }
  }
  plant.R = plant.R.cwiseProduct(p.motor_R_scale);
  plant.L = plant.L.cwiseProduct(p.motor_L_scale);
  plant.K_t = plant.K_t.cwiseProduct(p.motor_K_t_scale);
  return plant;
}

Eigen::VectorXd InitialJointAngles(const Scenario& scenario) {
  if (scenario.initial.q) return *scenario.initial.q;
  if (HasJointSpaceTrajectory(scenario)) {
    if (scenario.trajectory.via.empty()) throw std::invalid_argument("scenario: trajectory.via: no via points for q(0)");
    return scenario.trajectory.via.front();
  }
  const trajectories::OperationalTrajectory trajectory = MakeTrajectory(scenario);
  const double t0 = trajectory.start_time();
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = trajectory.Rotation(t0);
  pose.translation() = trajectory.Position(t0);
  if (HasAnalyticIk(scenario)) {
    // All 8 solutions, for a message that says which branch fails (docs/model.md §1).
    const manipulator::IkResult ik = manipulator::paper_arm::MakeInverseKinematics().Solve(pose);
    if (ik.status != manipulator::IkStatus::kSolved || !ik.has_solution(scenario.ik_solution)) {
      throw std::invalid_argument("scenario: the initial pose has no IK solution " +
                                  std::to_string(scenario.ik_solution) + " for q(0): " + ik.reason());
    }
    return ik.solution(scenario.ik_solution);
  }
  const manipulator::Chain chain = MakeRobot(scenario);
  const std::shared_ptr<const manipulator::IkSolver> solver = MakeIkSolver(scenario, chain);
  // The solver's joints are the free ones of a redundant arm (ik.lock); the locked ones
  // are at their values.
  const int free = solver->num_joints();
  manipulator::JointVectord q = manipulator::JointVectord::Zero(free);
  std::string why;
  if (!solver->Solve(pose, manipulator::JointVectord::Zero(free), q, why)) {
    throw std::invalid_argument("scenario: the initial pose has no IK solution for q(0) (" + solver->Describe() +
                                "): " + why + "; give initial.q");
  }
  const std::vector<std::pair<int, double>> locked = LockedJoints(scenario, chain);
  if (!locked.empty()) return manipulator::JointLock(chain, locked).ExpandPosition(q);
  return q;
}

DesiredMotionBlocks AddDesiredMotion(DiagramBuilder& builder, const Scenario& scenario,
                                     const manipulator::Chain& chain, const Eigen::VectorXd& initial_q,
                                     std::shared_ptr<const manipulator::JointSpaceReferenceTable> precomputed) {
  if (HasJointSpaceTrajectory(scenario)) {
    // Desired motion in joint space (no IK), and its tool pose for the reported errors.
    auto* source = builder.AddSystem<trajectories::JointTrajectorySource>("trajectory", MakeJointTrajectory(scenario));
    if (source->num_joints() != chain.num_joints()) {
      throw std::invalid_argument("scenario: trajectory.via: the points have " + std::to_string(source->num_joints()) +
                                  " joints; the robot has " + std::to_string(chain.num_joints()));
    }
    auto* pose = builder.AddSystem<DesiredToolPose>("desired_tool_pose", chain);
    builder.Connect(source->GetOutputPort("q_d"), pose->GetInputPort("q_d"));
    DesiredMotionBlocks out;
    out.joint_trajectory = source;
    out.q_d = &source->GetOutputPort("q_d");
    out.qdot_d = &source->GetOutputPort("qdot_d");
    out.qddot_d = &source->GetOutputPort("qddot_d");
    out.qdddot_d = &source->GetOutputPort("qdddot_d");
    out.position_d = &pose->GetOutputPort("position");
    out.rotation_d = &pose->GetOutputPort("rotation");
    return out;
  }
  const bool with_jerk = scenario.controller.use_reference_jerk;
  // Desired motion in operational space, then in joint space (docs/model.md §1, §4).
  auto* trajectory = builder.AddSystem<trajectories::OperationalTrajectorySource>("trajectory",
                                                                                   MakeTrajectory(scenario));
  manipulator::JointSpaceReferenceOptions ik_options;
  ik_options.solution_number = scenario.ik_solution;
  ik_options.with_jerk = with_jerk;
  ik_options.unwrap_period = scenario.ik_unwrap_period_s;
  ik_options.initial_reference = manipulator::JointVectord(initial_q);
  ik_options.locked_joints = LockedJoints(scenario, chain);
  ik_options.precomputed = std::move(precomputed);
  auto* ik = builder.AddSystem<manipulator::JointSpaceReference>("inverse_kinematics", chain,
                                                                 MakeIkSolver(scenario, chain), ik_options);
  builder.Connect(trajectory->get_position_output_port(), ik->GetInputPort("position"));
  builder.Connect(trajectory->get_rotation_output_port(), ik->GetInputPort("rotation"));
  builder.Connect(trajectory->get_twist_output_port(), ik->GetInputPort("twist"));
  builder.Connect(trajectory->get_acceleration_output_port(), ik->GetInputPort("acceleration"));
  if (with_jerk) builder.Connect(trajectory->get_jerk_output_port(), ik->GetInputPort("jerk"));
  DesiredMotionBlocks out;
  out.trajectory = trajectory;
  out.inverse_kinematics = ik;
  out.q_d = &ik->GetOutputPort("q_d");
  out.qdot_d = &ik->GetOutputPort("qdot_d");
  out.qddot_d = &ik->GetOutputPort("qddot_d");
  out.qdddot_d = &ik->GetOutputPort("qdddot_d");
  out.position_d = &trajectory->get_position_output_port();
  out.rotation_d = &trajectory->get_rotation_output_port();
  return out;
}

ReferenceDiagram BuildReferenceDiagram(const Scenario& scenario,
                                       std::shared_ptr<const manipulator::JointSpaceReferenceTable> precomputed) {
  ValidateScenario(scenario);
  ReferenceDiagram out;
  const manipulator::Chain chain = MakeRobot(scenario);
  out.initial_q = InitialJointAngles(scenario);

  DiagramBuilder builder("rled");
  const int n = chain.num_joints();
  if (out.initial_q.size() != n) {
    throw std::invalid_argument("scenario: initial.q: must have " + std::to_string(n) +
                                " entries (one per joint of the robot), got " + std::to_string(out.initial_q.size()));
  }
  const DesiredMotionBlocks desired = AddDesiredMotion(builder, scenario, chain, out.initial_q, std::move(precomputed));

  // Plant (docs/model.md §2): motors and arm, with the scenario's plant factors (the
  // controller below keeps the nominal `motors` and `chain`).
  auto* motors = builder.AddSystem<actuators::DcMotors>("motors", PlantMotors(scenario), scenario.initial.current);
  manipulator::ArmDynamicsOptions arm_options;
  arm_options.max_joint_speed = scenario.max_joint_speed;
  auto* arm = builder.AddSystem<manipulator::ArmDynamics>("arm", MakePlantRobot(scenario), out.initial_q,
                                                          scenario.initial.qdot,
                                                          arm_options);
  const OutputPort& w_R = AddDisturbance(builder, "w_R", scenario.arm_disturbance);
  const OutputPort& w_A = AddDisturbance(builder, "w_A", scenario.motor_disturbance);

  // Controller (docs/model.md §3), with the plant's model as its nominal one: the paper's
  // uncertainty is the input-matrix error of the options (docs/model.md §4). Or a baseline.
  const OutputPort* voltage = nullptr;
  const OutputPort* sliding_variable = nullptr;
  const OutputPort* beta_hat = nullptr;
  if (scenario.controller_type == ControllerType::kAsmc) {
    auto* controller = builder.AddSystem<controllers::SlidingModeController>("controller", chain, scenario.motors,
                                                                             scenario.controller);
    builder.Connect(*desired.q_d, controller->get_q_d_input_port());
    builder.Connect(*desired.qdot_d, controller->get_qdot_d_input_port());
    builder.Connect(*desired.qddot_d, controller->get_qddot_d_input_port());
    builder.Connect(*desired.qdddot_d, controller->get_qdddot_d_input_port());
    builder.Connect(arm->get_q_output_port(), controller->get_q_input_port());
    builder.Connect(arm->get_qdot_output_port(), controller->get_qdot_input_port());
    builder.Connect(arm->get_qddot_output_port(), controller->get_qddot_input_port());
    voltage = &controller->get_voltage_output_port();
    sliding_variable = &controller->get_sliding_variable_output_port();
    beta_hat = &controller->get_beta_hat_output_port();
    out.controller = controller;
    out.voltage_controller = controller;
  } else {
    LeafSystem* controller = nullptr;
    if (scenario.controller_type == ControllerType::kPid) {
      std::optional<Eigen::VectorXd> feedforward;
      if (scenario.pid.back_emf_feedforward) feedforward = Eigen::VectorXd(actuators::JointBackEmfConstants(scenario.motors));
      controller = builder.AddSystem<controllers::PidVoltageController>("controller", n, scenario.pid.kp,
                                                                        scenario.pid.ki, scenario.pid.kd, feedforward);
    } else {
      auto* ctc = builder.AddSystem<controllers::ComputedTorqueController>("controller", chain, scenario.motors,
                                                                           scenario.computed_torque);
      builder.Connect(*desired.qddot_d, ctc->GetInputPort("qddot_d"));
      builder.Connect(motors->get_current_output_port(), ctc->get_current_input_port());
      controller = ctc;
    }
    builder.Connect(arm->get_q_output_port(), controller->GetInputPort("q"));
    builder.Connect(arm->get_qdot_output_port(), controller->GetInputPort("qdot"));
    builder.Connect(*desired.q_d, controller->GetInputPort("q_d"));
    builder.Connect(*desired.qdot_d, controller->GetInputPort("qdot_d"));
    voltage = &controller->GetOutputPort("v");
    if (scenario.controller.sample_period > 0) {
      auto* hold = builder.AddSystem<ZeroOrderHold>("voltage_hold", scenario.controller.sample_period, n);
      builder.Connect(*voltage, hold->get_input_port());
      voltage = &hold->get_output_port();
    }
    if (scenario.controller.clip_voltage) {
      const Eigen::VectorXd v_max = scenario.motors.V_max;
      auto* clip = builder.AddSystem<Saturation>("voltage_clip", -v_max, v_max);
      builder.Connect(*voltage, clip->get_input_port());
      voltage = &clip->get_output_port();
    }
    auto* s = builder.AddSystem<SlidingVariable>("sliding_variable", n, scenario.controller.lambda);
    builder.Connect(arm->get_q_output_port(), s->GetInputPort("q"));
    builder.Connect(arm->get_qdot_output_port(), s->GetInputPort("qdot"));
    builder.Connect(arm->get_qddot_output_port(), s->GetInputPort("qddot"));
    builder.Connect(*desired.q_d, s->GetInputPort("q_d"));
    builder.Connect(*desired.qdot_d, s->GetInputPort("qdot_d"));
    builder.Connect(*desired.qddot_d, s->GetInputPort("qddot_d"));
    auto* zero = builder.AddSystem<ConstantSource>("beta_hat", 0.0);
    sliding_variable = &s->GetOutputPort("s");
    beta_hat = &zero->get_output_port();
    out.voltage_controller = controller;
  }
  builder.Connect(*voltage, motors->get_voltage_input_port());
  builder.Connect(arm->get_qdot_output_port(), motors->get_joint_velocity_input_port());
  builder.Connect(w_A, motors->get_disturbance_input_port());
  builder.Connect(motors->get_torque_output_port(), arm->get_torque_input_port());
  builder.Connect(w_R, arm->get_disturbance_input_port());

  // Everything timeseries.csv is made of.
  auto* signals = builder.AddSystem<Multiplexer>(
      "signals", std::vector<PortSpec>{{"q", n}, {"qdot", n}, {"q_d", n}, {"qdot_d", n}, {"s", n}, {"beta_hat", 1},
                                       {"v", n}, {"i", n}, {"p_d", 3}, {"R_d", 9}, {"p", 3}, {"R", 9}});
  builder.Connect(arm->get_q_output_port(), signals->GetInputPort("q"));
  builder.Connect(arm->get_qdot_output_port(), signals->GetInputPort("qdot"));
  builder.Connect(*desired.q_d, signals->GetInputPort("q_d"));
  builder.Connect(*desired.qdot_d, signals->GetInputPort("qdot_d"));
  builder.Connect(*sliding_variable, signals->GetInputPort("s"));
  builder.Connect(*beta_hat, signals->GetInputPort("beta_hat"));
  builder.Connect(*voltage, signals->GetInputPort("v"));
  builder.Connect(motors->get_current_output_port(), signals->GetInputPort("i"));
  // The desired pose as the IK block got it, so that the end-effector errors need no
  // second evaluation of the trajectory.
  builder.Connect(*desired.position_d, signals->GetInputPort("p_d"));
  builder.Connect(*desired.rotation_d, signals->GetInputPort("R_d"));
  // The tool pose from the arm block, whose forward dynamics has the frames of q already,
  // so that the end-effector errors need no kinematics of their own.
  builder.Connect(arm->get_tool_position_output_port(), signals->GetInputPort("p"));
  builder.Connect(arm->get_tool_rotation_output_port(), signals->GetInputPort("R"));
  out.layout = ReferenceLogLayout(n);
  auto* logger =
      builder.AddSystem<VectorLogger>("logger", out.layout.size(), scenario.log_period_s, LogColumns(n));
  builder.Connect(signals->get_output_port(), logger->get_input_port());

  out.diagram = builder.Build();
  out.trajectory = desired.trajectory;
  out.inverse_kinematics = desired.inverse_kinematics;
  out.joint_trajectory = desired.joint_trajectory;
  out.motors = motors;
  out.arm = arm;
  out.logger = logger;
  return out;
}

}  // namespace rled::diagrams
