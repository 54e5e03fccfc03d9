#pragma once

#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>

namespace rled {

/// Tolerances and step bounds of the error-controlled integrators.
///
/// A step is accepted when the RMS over the states of e_i / (atol + rtol·|x_i|)
/// is at most 1, where e is the embedded error estimate and |x_i| the larger of
/// the state's magnitudes at both ends of the step (Hairer, Nørsett & Wanner I,
/// §II.4). So rtol bounds the relative error per step of large states and atol
/// the absolute error of states near zero.
struct ErrorControlOptions {
  double relative_tolerance = 1e-6;
  double absolute_tolerance = 1e-9;
  /// First step (s); 0: automatic (Hairer's starting-step heuristic, one extra
  /// derivative evaluation).
  double initial_step = 0.0;
  /// Below this step (s) the integrator gives up with an rled::SimulationError:
  /// the solution is near a singularity or too stiff for the method.
  double min_step = 1e-14;
  double max_step = std::numeric_limits<double>::infinity();

  /// Throws std::invalid_argument naming `integrator_name`, the option and its value
  /// unless: both tolerances are finite and >= 0 and not both 0, the relative
  /// tolerance is below 1, initial_step and min_step are finite and >= 0,
  /// max_step > 0 (may be infinite), min_step <= max_step, initial_step <= max_step.
  void Validate(const char* integrator_name) const {
    auto fail = [integrator_name](const char* option, double value, const char* rule) {
      std::ostringstream s;
      s << "integrator '" << integrator_name << "': ErrorControlOptions::" << option << " = " << value
        << "; it must " << rule;
      throw std::invalid_argument(s.str());
    };
    if (!(relative_tolerance >= 0.0 && relative_tolerance < 1.0)) {
      fail("relative_tolerance", relative_tolerance, "lie in [0, 1)");
    }
    if (!(absolute_tolerance >= 0.0) || !std::isfinite(absolute_tolerance)) {
      fail("absolute_tolerance", absolute_tolerance, "be finite and >= 0");
    }
    if (relative_tolerance == 0.0 && absolute_tolerance == 0.0) {
      fail("absolute_tolerance", absolute_tolerance, "be positive when relative_tolerance is 0");
    }
    if (!(initial_step >= 0.0) || !std::isfinite(initial_step)) {
      fail("initial_step", initial_step, "be finite and >= 0 (0: automatic)");
    }
    if (!(min_step >= 0.0) || !std::isfinite(min_step)) {
      fail("min_step", min_step, "be finite and >= 0");
    }
    if (!(max_step > 0.0)) fail("max_step", max_step, "be positive (infinity: no limit)");
    if (min_step > max_step) fail("min_step", min_step, "not exceed max_step");
    if (initial_step > max_step) fail("initial_step", initial_step, "not exceed max_step");
  }
};

}  // namespace rled
