#pragma once

#include <limits>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

namespace rled {

class Context;
class System;

/// Counters every integrator keeps; `extra` holds method-specific ones (e.g. CVODE's
/// Newton iterations) as name/value pairs.
struct IntegratorStatistics {
  long steps = 0;
  long rejected_steps = 0;
  long derivative_evaluations = 0;
  std::vector<std::pair<std::string, double>> extra;
};

/// Advances the continuous state of a system's root context, x_c' = f(t, x_c), with
/// discrete state and inputs held. The Simulator owns one and calls, in this order:
/// Initialize() once, then Step() repeatedly, and Reset() after every discontinuity
/// (a discrete update or a state change from outside) so that multistep or FSAL
/// methods forget their history.
///
/// Every derivative evaluation goes through EvalDerivatives(), which counts it and
/// stops the run with an rled::SimulationError naming the system, the state and the
/// time when a derivative is NaN or Inf.
class Integrator {
 public:
  Integrator(const Integrator&) = delete;
  Integrator& operator=(const Integrator&) = delete;
  virtual ~Integrator();

  /// "rk4", "dopri54", "cvode-bdf", ...
  virtual std::string name() const = 0;
  /// True for methods whose step size adapts to an error estimate.
  virtual bool is_error_controlled() const { return false; }

  /// Binds to `system` and its root `context`, sizes every buffer (the only
  /// allocations), and resets statistics. This clears `extra` too, so an integrator
  /// (re-)creates its named extras in DoInitialize(), and Step() only updates their
  /// values (which allocates nothing).
  void Initialize(const System& system, Context* context);
  /// Forgets history after a discontinuity at the context's current time and state.
  /// Also ends the validity of CalcDenseOutput().
  void Reset();

  /// Advances the context from its time t toward `t_stop` > t by one step, never
  /// past it; on return the context holds the new time and state (t_stop exactly
  /// when the step reaches it).
  void Step(double t_stop);

  /// True when CalcDenseOutput() can interpolate within the last accepted step.
  virtual bool supports_dense_output() const { return false; }
  /// The continuous state at `t` inside the last accepted step [t_prev, t_new] (the
  /// method's own interpolant: CVODE's Nordsieck history, Dormand–Prince's order-4
  /// continuous extension), written into `x` (num_continuous_states() elements).
  /// Valid after a Step() that accepted a step and until the next Step(), Reset() or
  /// Initialize(); reads no context and evaluates no derivative; allocates nothing.
  /// Throws std::logic_error when the integrator has no dense output or no step to
  /// interpolate, std::out_of_range when `t` lies outside the last step.
  void CalcDenseOutput(double t, Eigen::Ref<Eigen::VectorXd> x) const;

  const IntegratorStatistics& get_statistics() const { return statistics_; }
  bool is_initialized() const { return system_ != nullptr; }

 protected:
  Integrator() = default;

  virtual void DoInitialize() {}
  virtual void DoReset() {}
  virtual void DoStep(double t_stop) = 0;
  /// For integrators whose supports_dense_output() is true: the state at `t`, which
  /// CalcDenseOutput() has checked to lie in [dense_output_start(), the context's time].
  virtual void DoCalcDenseOutput(double t, Eigen::Ref<Eigen::VectorXd> x) const;
  /// Integrators with dense output call this when a step from `t_start` is accepted
  /// (before AcceptStep()), or with NaN when the last step cannot be interpolated.
  void set_dense_output_start(double t_start) { dense_start_ = t_start; }
  double dense_output_start() const { return dense_start_; }

  /// xdot = f(t, x): sets the context's time and continuous state, evaluates, counts,
  /// and checks that every derivative is finite; throws an rled::SimulationError
  /// (DescribeNonFiniteDerivative()) if one is not.
  void EvalDerivatives(double t, const Eigen::Ref<const Eigen::VectorXd>& x,
                       Eigen::Ref<Eigen::VectorXd> xdot);
  /// Like EvalDerivatives() (and counted the same way), but a NaN or infinite
  /// derivative makes it return false instead of throwing, and is remembered in
  /// last_non_finite_derivative(). For trial points that a method can give up by
  /// retrying with a smaller step (Runge–Kutta stages, CVODE's Newton iterates).
  /// Does not allocate. Exceptions thrown by the system itself still propagate.
  [[nodiscard]] bool TryEvalDerivatives(double t, const Eigen::Ref<const Eigen::VectorXd>& x,
                                        Eigen::Ref<Eigen::VectorXd> xdot);

  /// A derivative that was not finite: the first non-finite entry of one evaluation.
  struct NonFiniteDerivative {
    int index = -1;  // into the continuous state; -1: none since the last clear
    double t = 0.0;
    double value = 0.0;  // NaN or ±inf
  };
  /// The last non-finite derivative met by TryEvalDerivatives() or EvalDerivatives()
  /// since Initialize() or clear_non_finite_derivative().
  const NonFiniteDerivative& last_non_finite_derivative() const { return last_non_finite_; }
  void clear_non_finite_derivative() { last_non_finite_ = {}; }
  /// "the time derivative of state 'v' (index 1 of 'plant/arm') is NaN at t = 0.5 s
  /// (integrator 'dopri54')": the message EvalDerivatives() throws.
  std::string DescribeNonFiniteDerivative(const NonFiniteDerivative& bad) const;
  /// Stores an accepted step's result into the context (and counts the step).
  void AcceptStep(double t, const Eigen::Ref<const Eigen::VectorXd>& x);
  void CountRejectedStep() { ++statistics_.rejected_steps; }

  const System& system() const { return *system_; }
  Context& context() { return *context_; }
  const Context& context() const { return *context_; }
  int num_states() const { return num_states_; }
  IntegratorStatistics& mutable_statistics() { return statistics_; }

 private:
  const System* system_ = nullptr;
  Context* context_ = nullptr;
  int num_states_ = 0;
  IntegratorStatistics statistics_;
  NonFiniteDerivative last_non_finite_;
  // Start of the last accepted step that CalcDenseOutput() may interpolate; NaN: none.
  double dense_start_ = std::numeric_limits<double>::quiet_NaN();
  double dense_end_ = std::numeric_limits<double>::quiet_NaN();
};

/// Fixed-step methods share a step size h; a step is min(h, t_stop − t).
class FixedStepIntegrator : public Integrator {
 public:
  double step_size() const { return step_size_; }

 protected:
  /// `step_size` > 0 and finite, or std::invalid_argument naming the integrator.
  FixedStepIntegrator(const char* name, double step_size);

 private:
  double step_size_;
};

}  // namespace rled
