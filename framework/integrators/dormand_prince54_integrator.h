#pragma once

#include <string>

#include <Eigen/Core>

#include "rled/framework/integrators/error_control_options.h"
#include "rled/framework/integrators/integrator.h"

namespace rled {

/// The explicit Runge–Kutta pair of Dormand & Prince (1980), order 5 with an
/// embedded order-4 error estimate, as in Hairer's DOPRI5: seven stages, the last
/// one being the derivative at the new point, which is reused as the first stage
/// of the next step (FSAL), so an accepted step costs six evaluations.
///
/// Error control: a step is accepted when the RMS norm of the error estimate
/// scaled by atol + rtol·max(|x_old|, |x_new|) is at most 1 (see
/// ErrorControlOptions). The next step is h·min(5, max(0.2, 0.9·err^(−1/5))),
/// with no growth right after a rejection; a step clipped to land on t_stop does
/// not shrink the step used afterwards. When the error would need a step below
/// min_step (or below what the time's resolution can represent) the integrator
/// throws an rled::SimulationError; the context is left at the last accepted
/// time and state.
///
/// Non-finite trial stages: a NaN or Inf derivative at a trial stage (an overly
/// long step can leave the region where the system is defined) rejects the step
/// and retries with a quarter of it. Only when the step cannot be reduced below
/// min_step does the integrator throw the SimulationError naming the state, its
/// system and the time, as EvalDerivatives() does. A non-finite derivative at the
/// accepted point itself cannot be stepped around and throws at once.
///
/// The default of the Simulator. For stiff systems (time constants far apart,
/// e.g. motor inductances against arm dynamics) prefer CvodeIntegrator (BDF).
class DormandPrince54Integrator final : public Integrator {
 public:
  /// Throws std::invalid_argument for invalid options (ErrorControlOptions::Validate).
  explicit DormandPrince54Integrator(ErrorControlOptions options = {});

  /// "dopri54".
  std::string name() const override;
  bool is_error_controlled() const override { return true; }
  /// Hairer's order-4 continuous extension of DOPRI5 (Hairer, Nørsett & Wanner I,
  /// §II.6, the dense output of the code DOPRI5), from the stages of the last step.
  bool supports_dense_output() const override { return true; }
  const ErrorControlOptions& options() const { return options_; }

 private:
  void DoInitialize() override;
  void DoReset() override;
  void DoStep(double t_stop) override;
  void DoCalcDenseOutput(double t, Eigen::Ref<Eigen::VectorXd> x) const override;

  // Hairer's starting step (Hairer, Nørsett & Wanner I, §II.4) from (t, x0_, k1_),
  // limited to `max_h`.
  double StartingStep(double t, double max_h, double h_min);
  // Stages 2–7 and x1_ for a step h from (t, x0_, k1_) ending at t_end; false as
  // soon as a stage's derivative is not finite (TryEvalDerivatives()).
  bool TryStages(double t, double h, double t_end);
  // Throws the SimulationError for a non-finite trial stage that a step of
  // `h` >= `h_min` from `t` could not avoid, after restoring the context to (t, x0_).
  [[noreturn]] void ThrowNonFiniteStage(double t, double h, double h_min);
  // The scaled RMS norm of err_ (see class comment).
  double ErrorNorm() const;
  void UpdateExtraStatistics(double h);

  ErrorControlOptions options_;
  // Step the controller proposes for the next step; 0 before the first one.
  double h_next_ = 0.0;
  // Whether k1_ holds f at (t_last_, x_last_), i.e. at the context's current
  // time and state, saved from the previous step's last stage.
  bool fsal_valid_ = false;
  double t_last_ = 0.0;
  double h_last_ = 0.0;  // the last accepted step, from t_last_ − h_last_ to t_last_
  double smallest_step_ = 0.0;
  double largest_step_ = 0.0;
  long non_finite_rejections_ = 0;

  Eigen::VectorXd x0_, x1_, stage_, err_;
  Eigen::VectorXd k1_, k2_, k3_, k4_, k5_, k6_, k7_;
};

}  // namespace rled
