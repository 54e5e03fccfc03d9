#include "rled/framework/integrators/dormand_prince54_integrator.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <utility>

#include "rled/framework/context.h"
#include "rled/framework/error.h"
#include "rled/framework/integrators/integrator_util.h"
#include "rled/framework/system.h"

namespace rled {
namespace {

// Dormand & Prince (1980) coefficients, as in Hairer, Nørsett & Wanner I, Table II.5.2.
constexpr double c2 = 1.0 / 5, c3 = 3.0 / 10, c4 = 4.0 / 5, c5 = 8.0 / 9;
constexpr double a21 = 1.0 / 5;
constexpr double a31 = 3.0 / 40, a32 = 9.0 / 40;
constexpr double a41 = 44.0 / 45, a42 = -56.0 / 15, a43 = 32.0 / 9;
constexpr double a51 = 19372.0 / 6561, a52 = -25360.0 / 2187, a53 = 64448.0 / 6561, a54 = -212.0 / 729;
constexpr double a61 = 9017.0 / 3168, a62 = -355.0 / 33, a63 = 46732.0 / 5247, a64 = 49.0 / 176,
                 a65 = -5103.0 / 18656;
// The fifth-order weights; also the seventh stage's row (FSAL).
constexpr double b1 = 35.0 / 384, b3 = 500.0 / 1113, b4 = 125.0 / 192, b5 = -2187.0 / 6784, b6 = 11.0 / 84;
// b − b̂: the fifth- minus the fourth-order weights, for the error estimate.
constexpr double e1 = 71.0 / 57600, e3 = -71.0 / 16695, e4 = 71.0 / 1920, e5 = -17253.0 / 339200,
                 e6 = 22.0 / 525, e7 = -1.0 / 40;

// The dense output of DOPRI5 (Hairer's code, contd5): the order-4 continuous extension.
constexpr double d1 = -12715105075.0 / 11282082432.0, d3 = 87487479700.0 / 32700410799.0,
                 d4 = -10690763975.0 / 1880347072.0, d5 = 701980252875.0 / 199316789632.0,
                 d6 = -1453857185.0 / 822651844.0, d7 = 69997945.0 / 29380423.0;

// Step-size controller (Hairer's defaults): h_new = h · clamp(0.9 err^(−1/5), 0.2, 5).
constexpr double kSafety = 0.9;
constexpr double kMinFactor = 0.2;
constexpr double kMaxFactor = 5.0;
// A step may stretch by 1% to land on t_stop instead of leaving a sliver (which
// would cost a full step for nothing); the error grows by at most 1.01^5 ≈ 5%.
constexpr double kMaxStretch = 1.01;
// Steps shorter than this many ulps of t cannot advance t meaningfully.
constexpr double kTimeResolutionUlps = 16.0;
// A step whose trial stage has a non-finite derivative is retried this much shorter.
// The error estimate says nothing then, so the cut is a fixed, firm one.
constexpr double kNonFiniteStageFactor = 0.25;

// Indices into IntegratorStatistics::extra, named in DoInitialize().
enum Extra : int { kLastStepSize, kSmallestStep, kLargestStep, kNonFiniteRejections };

}  // namespace

DormandPrince54Integrator::DormandPrince54Integrator(ErrorControlOptions options) : options_(options) {
  options_.Validate("dopri54");
}

std::string DormandPrince54Integrator::name() const { return "dopri54"; }

void DormandPrince54Integrator::DoInitialize() {
  const int n = num_states();
  for (Eigen::VectorXd* v : {&x0_, &x1_, &stage_, &err_, &k1_, &k2_, &k3_, &k4_, &k5_, &k6_, &k7_}) {
    v->setZero(n);
  }
  h_next_ = std::min(options_.initial_step, options_.max_step);
  fsal_valid_ = false;
  smallest_step_ = std::numeric_limits<double>::infinity();
  largest_step_ = 0.0;
  non_finite_rejections_ = 0;
  // Initialize() cleared the extras; name them again here. DoStep only updates the
  // values (no allocation).
  mutable_statistics().extra = {
      {"last_step_size", 0.0}, {"smallest_step", 0.0}, {"largest_step", 0.0}, {"non_finite_rejections", 0.0}};
}

void DormandPrince54Integrator::DoReset() {
  // The derivative at the current point may have jumped. The step size is kept:
  // it is usually a good guess, and the error test corrects it if not.
  fsal_valid_ = false;
}

double DormandPrince54Integrator::ErrorNorm() const {
  const double rtol = options_.relative_tolerance;
  const double atol = options_.absolute_tolerance;
  double sum = 0.0;
  for (Eigen::Index i = 0; i < err_.size(); ++i) {
    const double scale = atol + rtol * std::max(std::abs(x0_[i]), std::abs(x1_[i]));
    const double r = err_[i] / scale;
    sum += r * r;
  }
  return std::sqrt(sum / static_cast<double>(err_.size()));
}

double DormandPrince54Integrator::StartingStep(double t, double max_probe, double h_min) {
  // Hairer, Nørsett & Wanner I, §II.4 ("Starting step size"): a step whose
  // explicit Euler increment is 1% of the state, then corrected with an estimate
  // of the second derivative so that the local error is about the tolerance.
  const double rtol = options_.relative_tolerance;
  const double atol = options_.absolute_tolerance;
  const auto n = static_cast<double>(num_states());
  double d0 = 0.0, d1 = 0.0;
  for (Eigen::Index i = 0; i < x0_.size(); ++i) {
    const double scale = atol + rtol * std::abs(x0_[i]);
    d0 += (x0_[i] / scale) * (x0_[i] / scale);
    d1 += (k1_[i] / scale) * (k1_[i] / scale);
  }
  d0 = std::sqrt(d0 / n);
  d1 = std::sqrt(d1 / n);
  double h0 = (d0 < 1e-5 || d1 < 1e-5) ? 1e-6 : 0.01 * d0 / d1;
  // The probe must not look past t_stop: inputs beyond it may not be meaningful.
  h0 = std::min({h0, max_probe, options_.max_step});
  // A probe that leaves the region where f is finite is retried closer to t.
  for (;;) {
    stage_ = x0_ + h0 * k1_;
    if (TryEvalDerivatives(t + h0, stage_, k2_)) break;
    if (h0 <= h_min) ThrowNonFiniteStage(t, h0, h_min);
    h0 = std::max(kNonFiniteStageFactor * h0, h_min);
  }
  double d2 = 0.0;
  for (Eigen::Index i = 0; i < x0_.size(); ++i) {
    const double scale = atol + rtol * std::abs(x0_[i]);
    const double r = (k2_[i] - k1_[i]) / scale;
    d2 += r * r;
  }
  d2 = std::sqrt(d2 / n) / h0;
  const double d = std::max(d1, d2);
  const double h1 = d <= 1e-15 ? std::max(1e-6, h0 * 1e-3) : std::pow(0.01 / d, 1.0 / 5.0);
  return std::min({100.0 * h0, h1, options_.max_step});
}

void DormandPrince54Integrator::UpdateExtraStatistics(double h) {
  smallest_step_ = std::min(smallest_step_, h);
  largest_step_ = std::max(largest_step_, h);
  auto& extra = mutable_statistics().extra;
  extra[kLastStepSize].second = h;
  extra[kSmallestStep].second = smallest_step_;
  extra[kLargestStep].second = largest_step_;
}

bool DormandPrince54Integrator::TryStages(double t, double h, double t_end) {
  stage_ = x0_ + (h * a21) * k1_;
  if (!TryEvalDerivatives(t + c2 * h, stage_, k2_)) return false;
  stage_ = x0_ + h * (a31 * k1_ + a32 * k2_);
  if (!TryEvalDerivatives(t + c3 * h, stage_, k3_)) return false;
  stage_ = x0_ + h * (a41 * k1_ + a42 * k2_ + a43 * k3_);
  if (!TryEvalDerivatives(t + c4 * h, stage_, k4_)) return false;
  stage_ = x0_ + h * (a51 * k1_ + a52 * k2_ + a53 * k3_ + a54 * k4_);
  if (!TryEvalDerivatives(t + c5 * h, stage_, k5_)) return false;
  stage_ = x0_ + h * (a61 * k1_ + a62 * k2_ + a63 * k3_ + a64 * k4_ + a65 * k5_);
  if (!TryEvalDerivatives(t_end, stage_, k6_)) return false;
  x1_ = x0_ + h * (b1 * k1_ + b3 * k3_ + b4 * k4_ + b5 * k5_ + b6 * k6_);
  return TryEvalDerivatives(t_end, x1_, k7_);
}

void DormandPrince54Integrator::ThrowNonFiniteStage(double t, double h, double h_min) {
  // Leave the context at the last accepted point, not at a trial stage.
  context().SetTime(t);
  context().get_mutable_continuous_state() = x0_;
  const NonFiniteDerivative& bad = last_non_finite_derivative();
  std::ostringstream s;
  s << DescribeNonFiniteDerivative(bad) << ", at a trial stage of a step from t = ";
  s.precision(17);
  s << t;
  s.precision(3);
  s << " s; the step could not be reduced further (h = " << h << " s, minimum step " << h_min << " s)";
  throw SimulationError(s.str(), bad.t, system().GetPath());
}

void DormandPrince54Integrator::DoStep(double t_stop) {
  const double t = context().get_time();
  x0_ = context().get_continuous_state();
  if (num_states() == 0) {  // nothing to integrate: time just advances
    AcceptStep(t_stop, x0_);
    return;
  }

  // Reuse the last stage of the previous step only if the context still holds the
  // point it was evaluated at (Reset() also clears it after discontinuities).
  if (!(fsal_valid_ && internal::IsSameTime(t, t_last_) && x0_ == x1_)) {
    EvalDerivatives(t, x0_, k1_);
  }
  fsal_valid_ = false;  // until this step is accepted
  const double h_min = std::max(options_.min_step,
                                kTimeResolutionUlps * std::numeric_limits<double>::epsilon() * std::abs(t));
  if (h_next_ <= 0.0) h_next_ = StartingStep(t, t_stop - t, h_min);

  bool rejected = false;
  for (;;) {
    // Clip (or stretch by at most 1%) to land exactly on t_stop.
    double h = std::min(h_next_, options_.max_step);
    double t_end = t + h;
    bool clipped = false;
    if (t_stop - t <= kMaxStretch * h) {
      clipped = t_stop - t < h;
      h = t_stop - t;
      t_end = t_stop;
    }

    if (!TryStages(t, h, t_end)) {
      // A trial stage left the region where f is finite: the step was too long.
      CountRejectedStep();
      rejected = true;
      ++non_finite_rejections_;
      mutable_statistics().extra[kNonFiniteRejections].second = static_cast<double>(non_finite_rejections_);
      if (h <= h_min) ThrowNonFiniteStage(t, h, h_min);
      h_next_ = std::max(kNonFiniteStageFactor * h, h_min);
      continue;
    }
    err_ = h * (e1 * k1_ + e3 * k3_ + e4 * k4_ + e5 * k5_ + e6 * k6_ + e7 * k7_);
    const double err = ErrorNorm();  // NaN or Inf when the trial state overflowed

    if (err <= 1.0) {
      set_dense_output_start(t);
      AcceptStep(t_end, x1_);
      // FSAL: f(t_end, x1) is the next step's first stage. Swapping exchanges the
      // vectors' buffers, no copy and no allocation.
      std::swap(k1_, k7_);
      fsal_valid_ = true;
      t_last_ = t_end;
      h_last_ = h;
      double factor = err > 0.0 ? kSafety * std::pow(err, -0.2) : kMaxFactor;
      if (clipped) {
        // A step shortened to land on t_stop says nothing against the longer step
        // proposed before it; it can only lower that proposal.
        h_next_ = std::min(h_next_, h * factor);
      } else {
        factor = std::clamp(factor, kMinFactor, rejected ? 1.0 : kMaxFactor);
        h_next_ = h * factor;
      }
      h_next_ = std::clamp(h_next_, h_min, options_.max_step);
      UpdateExtraStatistics(h);
      return;
    }

    CountRejectedStep();
    rejected = true;
    const double factor = std::isfinite(err) ? std::max(kMinFactor, kSafety * std::pow(err, -0.2)) : kMinFactor;
    const double h_needed = h * factor;
    if (h <= h_min) {
      // Leave the context at the last accepted point, not at a trial stage.
      context().SetTime(t);
      context().get_mutable_continuous_state() = x0_;
      std::ostringstream s;
      s.precision(17);
      s << "integrator 'dopri54': at t = " << t << " s the error estimate needs a step of ";
      s.precision(3);
      s << h_needed << " s, below the minimum step " << h_min << " s (rtol " << options_.relative_tolerance
        << ", atol " << options_.absolute_tolerance
        << "): the solution may be approaching a singularity, or the system is too stiff for an explicit method";
      throw SimulationError(s.str(), t, system().GetPath());
    }
    h_next_ = std::max(h_needed, h_min);
  }
}

}  // namespace rled

namespace rled {

void DormandPrince54Integrator::DoCalcDenseOutput(double t, Eigen::Ref<Eigen::VectorXd> x) const {
  // After the accepted step, x0_ and x1_ hold its ends and k3_..k6_ its stages; FSAL
  // swapped the first stage f(t0, x0) into k7_ and f(t1, x1) into k1_.
  const double h = h_last_;
  const double theta = h > 0.0 ? (t - dense_output_start()) / h : 1.0;
  const double theta1 = 1.0 - theta;
  for (Eigen::Index i = 0; i < x.size(); ++i) {
    const double f0 = k7_[i], f1 = k1_[i];
    const double diff = x1_[i] - x0_[i];
    const double bspl = h * f0 - diff;
    const double r4 = diff - h * f1 - bspl;
    const double r5 = h * (d1 * f0 + d3 * k3_[i] + d4 * k4_[i] + d5 * k5_[i] + d6 * k6_[i] + d7 * f1);
    x[i] = x0_[i] + theta * (diff + theta1 * (bspl + theta * (r4 + theta1 * r5)));
  }
}

}  // namespace rled
