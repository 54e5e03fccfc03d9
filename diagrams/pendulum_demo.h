#pragma once

#include <memory>
#include <string>

#include "rled/framework/diagram.h"
#include "rled/framework/integrators/integrator.h"
#include "rled/framework/leaf_system.h"
#include "rled/framework/simulator.h"

namespace rled::diagrams {

/// A damped pendulum driven by a torque: m l² θ̈ = τ − b θ̇ − m g l sin θ.
///
///               ┌──────────────────┐
///   torque ───▶ │     Pendulum     │ ───▶ state [θ, θ̇]   (depends on state only)
///               │  state: θ, θ̇     │
///               └──────────────────┘
class Pendulum final : public LeafSystem {
 public:
  struct Parameters {
    double mass_kg = 1.0;
    double length_m = 0.5;
    double damping_Nms = 0.1;
    double gravity_mps2 = 9.81;
  };
  Pendulum(std::string name, Parameters parameters, double initial_angle_rad);

  /// Total mechanical energy m l² θ̇²/2 + m g l (1 − cos θ), for energy checks.
  double CalcEnergy(const Context& context) const;

 private:
  void CalcState(const Context& context, Eigen::Ref<Eigen::VectorXd> state) const;
  void DoCalcTimeDerivatives(const Context& context, Eigen::Ref<Eigen::VectorXd> xdot) const override;
  Parameters p_;
};

/// The demo's settings: a PD controller with gravity feedforward and torque
/// saturation swinging the pendulum from `initial_angle_rad` to `target_angle_rad`.
struct PendulumDemoOptions {
  Pendulum::Parameters pendulum;
  double initial_angle_rad = 0.0;
  double target_angle_rad = 2.0;
  double kp = 25.0;           // N·m/rad
  double kd = 6.0;            // N·m·s/rad
  double torque_limit_Nm = 6.0;
  double duration_s = 5.0;
  double log_period_s = 0.01;
};

/// The demo diagram:
///
///                                       [gravity_ff: m g l sin θ_ref]
///                                                    │ +
///   [setpoint] ─▶ (+) ─▶ [pd: K = [kp kd]] ─▶ (+) ◀──┘ ─▶ [torque_limit] ─▶ [pendulum] ─┬─▶ state
///                  ▲ −                                                               │
///                  └─────────────────────────────────────────────────────────────────┘
/// with a logger of [θ, θ̇, τ] every `log_period_s`.
std::unique_ptr<Diagram> BuildPendulumDemo(const PendulumDemoOptions& options);

struct PendulumDemoResult {
  double final_angle_rad = 0.0;
  double final_error_rad = 0.0;
  double overshoot_rad = 0.0;      // largest excursion beyond the target
  double settling_time_s = 0.0;    // first time after which |error| ≤ 2 % of the step stays
  double peak_torque_Nm = 0.0;
  SimulatorStatistics statistics;
  std::string csv_path;
};

/// Builds and runs the demo with `integrator`, writing `out_dir`/timeseries.csv.
/// The CSV is written even when the run fails (with what was logged), and then the
/// failure is rethrown.
PendulumDemoResult RunPendulumDemo(const PendulumDemoOptions& options, std::unique_ptr<Integrator> integrator,
                                   const std::string& out_dir);

}  // namespace rled::diagrams
