#pragma once

#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "rled/framework/integrators/integrator.h"

namespace rled {

/// The knobs common to the integrators, for command lines and scenario files. Each
/// integrator uses the ones that apply to it: fixed-step methods use step_size;
/// error-controlled ones use the tolerances and step limits.
struct IntegratorSettings {
  double step_size = 1e-3;           // s, euler and rk4
  double relative_tolerance = 1e-6;  // dopri54, cvode-*
  double absolute_tolerance = 1e-9;  // dopri54, cvode-*
  double max_step = 0.0;             // s, 0: unlimited
  double initial_step = 0.0;         // s, 0: automatic
  int max_order = 0;                 // cvode-*: highest order, 0: the method's (BDF 5, Adams 12)
  int max_error_test_failures = 20;  // cvode-*: per step (CvodeOptions::max_error_test_failures)
  double nonlinear_convergence_coefficient = 0.0;  // cvode-*: 0: CVODE's 0.1 (CvodeOptions)
};

/// The names MakeIntegrator() accepts: "euler", "rk4", "dopri54", "cvode-bdf", "cvode-adams".
std::vector<std::string> IntegratorNames();

/// A new integrator by name; an unknown name is an std::invalid_argument listing the
/// known ones.
std::unique_ptr<Integrator> MakeIntegrator(std::string_view name, const IntegratorSettings& settings = {});

}  // namespace rled
