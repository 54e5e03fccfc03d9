#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "rled/framework/context.h"
#include "rled/framework/integrators/integrator.h"
#include "rled/framework/system.h"

namespace rled {

/// What a run cost, for reports and the tuner.
struct SimulatorStatistics {
  std::string integrator;
  long steps = 0;
  long rejected_steps = 0;
  long derivative_evaluations = 0;
  long discrete_updates = 0;
  /// Discrete updates that changed the discrete state, so that the integrator was
  /// Reset() (an update that changes nothing keeps the integrator's history).
  long integrator_resets = 0;
  /// Publish events and periodic observers run on the integrator's dense output
  /// inside a step (Simulator::set_publish_by_interpolation()).
  long interpolated_publishes = 0;
  double simulated_time_s = 0.0;
  double wall_time_s = 0.0;
  /// Simulated seconds per wall-clock second.
  double realtime_factor() const { return wall_time_s > 0 ? simulated_time_s / wall_time_s : 0.0; }
  std::vector<std::pair<std::string, double>> extra;
};

/// Advances a System (usually a Diagram) through time with an interchangeable
/// Integrator.
///
/// One step, from time t:
///   1. discrete updates due at t are applied (all read the state before any writes),
///      and, if they changed the discrete state, the integrator is Reset() since the
///      right-hand side may have jumped (an unchanged x_d keeps its history);
///   2. the integrator advances x_c toward t_stop, never past it, landing on t_stop
///      exactly. t_stop = min(next discrete update, the AdvanceTo target) and, unless
///      publishing by interpolation, also the next periodic publish and observer time;
///   3. state and derivatives are checked for NaN/Inf (an rled::SimulationError
///      names the system, the state and the time);
///   3b. publishing by interpolation: every periodic publish and observer time t_e
///      strictly inside the step (t, t_new) runs, in time order, on the context set to
///      (t_e, x_c(t_e)) from the integrator's dense output; then the context is put
///      back to (t_new, x_c(t_new)), bit for bit;
///   4. publish events due at the new time, per-step publishes, and observers run.
/// Initialize() runs step 4 at the initial time.
class Simulator {
 public:
  using Observer = std::function<void(const Context&)>;

  /// Simulates `system` from `context` (a new default context when null). The
  /// simulator keeps a reference to `system`: keep it alive.
  explicit Simulator(const System& system, std::unique_ptr<Context> context = nullptr);
  ~Simulator();

  /// Replaces the integrator (default: Dormand–Prince 5(4), rtol 1e-6, atol 1e-9).
  template <class I, class... Args>
  I& ResetIntegrator(Args&&... args) {
    auto integrator = std::make_unique<I>(std::forward<Args>(args)...);
    I& ref = *integrator;
    SetIntegrator(std::move(integrator));
    return ref;
  }
  void SetIntegrator(std::unique_ptr<Integrator> integrator);
  Integrator& get_mutable_integrator() { return *integrator_; }
  const Integrator& get_integrator() const { return *integrator_; }

  /// Calls `observer` after every step (`period` = 0) or at every multiple of
  /// `period` seconds (the simulator stops there exactly).
  void AddObserver(Observer observer, double period = 0.0);

  /// Default true (docs/integrators.md, "Dense output and publishing by interpolation").
  /// true: periodic publish events and periodic observers do not stop
  /// the integrator when it has dense output (Integrator::supports_dense_output());
  /// they run at their exact times on the interpolated state (step 3b above). false,
  /// or an integrator without dense output: every such time ends a step, as discrete
  /// updates always do. Either way a publish sees the context at exactly its time.
  void set_publish_by_interpolation(bool enabled) { publish_by_interpolation_ = enabled; }
  bool get_publish_by_interpolation() const { return publish_by_interpolation_; }
  /// Whether the current integrator and setting publish by interpolation.
  bool publishes_by_interpolation() const {
    return publish_by_interpolation_ && integrator_->supports_dense_output();
  }

  /// Checks the context, binds the integrator, and publishes at the initial time.
  /// AdvanceTo() calls it when needed; call it again after changing the context.
  void Initialize();
  /// Advances to `t_final` (>= the current time).
  void AdvanceTo(double t_final);

  const Context& get_context() const { return *context_; }
  Context& get_mutable_context() { return *context_; }
  const System& get_system() const { return system_; }

  /// Counters of everything run since the last Initialize().
  SimulatorStatistics get_statistics() const;

 private:
  struct PeriodicObserver {
    Observer observer;
    double period;
  };

  void PublishAndObserve(bool per_step);
  void CheckFinite(const char* when) const;
  double NextStopTime(double t, double t_final, bool interpolate) const;
  double NextPublishOrObserverTime(double t) const;
  // Step 3b: publishes and observers at their times strictly inside (t0, t1), on the
  // integrator's dense output (`dense`) or on the unchanged state (a gap of ulps).
  void PublishInsideStep(double t0, double t1, bool dense);

  const System& system_;
  std::unique_ptr<Context> context_;
  std::unique_ptr<Integrator> integrator_;
  std::vector<Observer> per_step_observers_;
  std::vector<PeriodicObserver> periodic_observers_;
  Eigen::VectorXd discrete_scratch_;
  Eigen::VectorXd x_step_end_;     // x_c at the step's end, kept during step 3b
  Eigen::VectorXd x_interpolated_;  // the dense output at a publish time
  bool publish_by_interpolation_ = true;  // see set_publish_by_interpolation()
  long interpolated_publishes_ = 0;
  bool initialized_ = false;
  double start_time_ = 0.0;
  double wall_time_s_ = 0.0;
  long discrete_updates_ = 0;
  long integrator_resets_ = 0;
};

}  // namespace rled
