#pragma once
/// Everything that defines one run of the paper's system (docs/model.md §4): the robot, its
/// motors, the disturbances, the desired path, the controller, the initial state, the
/// integrator, the duration and what to report. PaperScenario() is the reference run;
/// scenario files (scenario_yaml.h) change any part of it.

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "rled/framework/integrators/integrator_factory.h"
#include "rled/systems/actuators/dc_motor_parameters.h"
#include "rled/systems/controllers/computed_torque_controller.h"
#include "rled/systems/controllers/sliding_mode_controller.h"
#include "rled/systems/disturbances/band_limited_noise_source.h"
#include "rled/systems/manipulator/chain.h"
#include "rled/systems/manipulator/types.h"
#include "rled/systems/trajectories/joint_trajectory.h"
#include "rled/systems/trajectories/operational_trajectory.h"

namespace rled::diagrams {

/// The arm (`robot:`), one of three (robot.h's MakeRobot turns it into a chain):
///  - `chain` set: a chain made in code (a test's, a program's own); no file can say this;
///  - `file` set: a robot file and its chain's base and tip links,
///    `robot: {file: arm.urdf, base: base_link, tip: tool0}` (robot.h: not read yet);
///  - else the built-in `model`: "paper" (docs/model.md §1–2), `robot: {model: paper}`.
/// The robot's number of joints n sizes every per-joint list of the scenario.
struct RobotSpec {
  std::string model = "paper";
  std::string file;
  std::string base;
  std::string tip;
  std::shared_ptr<const manipulator::Chain> chain;
};

/// A sinusoidal disturbance a ⊙ sin(ω t) (docs/model.md §4), plus optional band-limited noise.
struct DisturbanceSpec {
  Eigen::VectorXd amplitude = Eigen::VectorXd::Ones(6);  ///< N·m for w_R, V for w_A
  double frequency = 0.0;                                ///< ω, rad/s
  /// Band-limited noise added to the sinusoid (disturbances::BandLimitedNoiseSource).
  bool noise = false;
  disturbances::BandLimitedNoiseOptions noise_options;
};

/// The desired path: the paper's (docs/model.md §4), a list of operational segments, or a
/// joint-space path through via points (trajectories::JointTrajectory; no IK).
struct TrajectorySpec {
  /// "paper": trajectories::PaperTrajectory(). "segments": `segments`. "joint": `via`
  /// and `durations`. The fields of the other kinds are ignored.
  std::string kind = "paper";
  std::vector<trajectories::Segment> segments;
  double start_time = 0.0;
  /// kind "joint": the via points (n entries each, rad) and the m = via − 1 segment durations (s).
  std::vector<Eigen::VectorXd> via;
  std::vector<double> durations;
};

/// The initial state (docs/model.md §4): q(0) = IK solution of the initial pose (a joint
/// path: its first via point) unless given, q̇(0) = 0, i(0) = 0. n entries each.
struct InitialState {
  std::optional<Eigen::VectorXd> q;
  Eigen::VectorXd qdot = Eigen::VectorXd::Zero(6);
  Eigen::VectorXd current = Eigen::VectorXd::Zero(6);
};

/// Which controller drives the motors (`controller.type`): the paper's sliding-mode
/// controller or one of the baselines, for comparison on the same scenario.
enum class ControllerType {
  kAsmc,            ///< controllers::SlidingModeController with Scenario::controller (the paper's)
  kPid,             ///< controllers::PidVoltageController with Scenario::pid
  kComputedTorque,  ///< controllers::ComputedTorqueController with Scenario::computed_torque
};

/// The PID-on-voltage baseline (controllers::PidVoltageController): per-joint gains.
/// The defaults are those of docs/controllers.md's smoke test.
struct PidSpec {
  Eigen::VectorXd kp = Eigen::VectorXd::Constant(6, 200.0);  ///< V/rad
  Eigen::VectorXd ki = Eigen::VectorXd::Constant(6, 400.0);  ///< V/(rad·s)
  Eigen::VectorXd kd = Eigen::VectorXd::Constant(6, 2.0);    ///< V·s/rad
  bool back_emf_feedforward = true;                          ///< adds K_v q̇_d
};

/// How the simulated plant differs from the model the controller is given (`plant:`),
/// per joint, as factors on `motors` and the robot's links: the controller (and IK) keep
/// the nominal values, the motors block and the arm get the scaled ones. All ones: the
/// plant is the model (docs/model.md §4). Robust tuning perturbs these (docs/tuning.md).
struct PlantSpec {
  Eigen::VectorXd motor_R_scale = Eigen::VectorXd::Ones(6);    ///< on motors.R
  Eigen::VectorXd motor_L_scale = Eigen::VectorXd::Ones(6);    ///< on motors.L
  Eigen::VectorXd motor_K_t_scale = Eigen::VectorXd::Ones(6);  ///< on motors.K_t
  /// On each link's mass and rotational inertia (its centre of mass stays): M(q) and g(q)
  /// of the simulated arm.
  Eigen::VectorXd link_mass_scale = Eigen::VectorXd::Ones(6);
};

/// What a run writes (apps/simulate_command.h).
struct OutputSpec {
  std::string directory = "out";
  bool figures = true;
};

/// A joint held fixed by the IK block: its name in the robot, and its value (rad, or m if
/// prismatic); no value: the joint's entry of initial.q.
struct LockedJointSpec {
  std::string joint;
  std::optional<double> value;
};

struct Scenario {
  std::string name = "paper";
  RobotSpec robot;
  /// The motors, as the controller knows them and (times `plant`'s factors) as simulated.
  actuators::DcMotorParameters motors = actuators::PaperMotorParameters();
  /// `motors: {file: y.yaml}`: the file `motors` were read from (robot.h's LoadMotorsFile),
  /// written back instead of the values. Empty: the values are the scenario's own.
  std::string motors_file;
  PlantSpec plant;
  DisturbanceSpec arm_disturbance;    ///< w_R
  DisturbanceSpec motor_disturbance;  ///< w_A
  TrajectorySpec trajectory;
  int ik_solution = 2;              ///< docs/model.md §1: the paper tracks solution 2
  double ik_unwrap_period_s = 0.1;  ///< the IK block's branch reference update (JointSpaceReferenceOptions)
  /// `ik.lock`: the joints an arm of n > 6 joints holds fixed on an operational path, n − 6
  /// of them (JointSpaceReferenceOptions::locked_joints; docs/manipulator.md, "Redundant arms").
  std::vector<LockedJointSpec> ik_lock;
  /// The controller: `controller_type` picks the block. The sliding-mode options also give
  /// λ and Φ of the reported s = ë + 2λė + λ²e for every type; for the baselines,
  /// `controller.clip_voltage` clips their v at ±V_max and `controller.sample_period`
  /// holds it (zero-order hold) between samples, as for the ASMC.
  ControllerType controller_type = ControllerType::kAsmc;
  controllers::SlidingModeControllerOptions controller;
  PidSpec pid;
  controllers::ComputedTorqueControllerOptions computed_torque;
  InitialState initial;
  std::string integrator = "cvode-bdf";
  IntegratorSettings integrator_settings;
  double duration_s = 8.0;
  double log_period_s = 1e-3;
  /// Start of the steady window over which the steady-state errors are reported.
  double steady_from_s = 3.0;
  /// Divergence guard of the arm (ArmDynamicsOptions::max_joint_speed), rad/s.
  double max_joint_speed = 100.0;
  OutputSpec output;
};

/// docs/model.md §4 exactly: controller (55) with update law (52), λ = 10, Φ = 0.01, γ = 1e4,
/// β̂(0) = 0, consistent back-EMF model, B̂3 = (1 + 0.4 sin 10t) B3; w_R = 1 sin 10t N·m,
/// w_A = 1 sin 5t V; the paper's path; q(0) from IK solution 2; no voltage clipping;
/// 8 s; CVODE BDF (rtol 1e-6, atol 1e-9).
Scenario PaperScenario();

/// Sets the simulated time. A steady window (steady_from_s) that would no longer start
/// before the end then starts halfway through: what `rled simulate --duration` and a
/// scenario file that gives duration_s but not steady_from_s do.
void SetScenarioDuration(Scenario& scenario, double duration_s);

/// Whether the desired motion is given in joint space (trajectory.kind "joint": no IK).
bool HasJointSpaceTrajectory(const Scenario& scenario);

/// The operational trajectory the scenario describes (std::invalid_argument for kind "joint").
trajectories::OperationalTrajectory MakeTrajectory(const Scenario& scenario);

/// The joint trajectory of kind "joint" (std::invalid_argument for the other kinds, or
/// naming trajectory.via / trajectory.durations when they do not make one).
trajectories::JointTrajectory MakeJointTrajectory(const Scenario& scenario);

/// Every per-joint list of `scenario` (motors, plant factors, disturbances, PID gains,
/// initial q̇ and i) that does not have `num_joints` entries but has one value throughout
/// (ones, zeros, a constant gain) gets that value on `num_joints` joints; the others are
/// left for ValidateScenario to name. What a scenario file that changes the robot gets
/// for the keys it leaves out.
void FitScenarioToJoints(Scenario& scenario, int num_joints);

/// The field paths (e.g. "controller.phi") where `a` and `b` differ; empty when equal.
std::vector<std::string> ScenarioDifferences(const Scenario& a, const Scenario& b);
inline bool operator==(const Scenario& a, const Scenario& b) { return ScenarioDifferences(a, b).empty(); }

/// Checks values a file cannot express wrongly by type (ranges, and the sizes of the
/// per-joint lists against the robot's n, robot.h's RobotJoints); throws
/// std::invalid_argument naming the field.
void ValidateScenario(const Scenario& scenario);

}  // namespace rled::diagrams
