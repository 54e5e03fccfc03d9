#include "rled/framework/integrators/integrator_factory.h"

#include <limits>
#include <stdexcept>

#include "rled/framework/integrators/cvode_integrator.h"
#include "rled/framework/integrators/dormand_prince54_integrator.h"
#include "rled/framework/integrators/explicit_euler_integrator.h"
#include "rled/framework/integrators/runge_kutta4_integrator.h"

namespace rled {

std::vector<std::string> IntegratorNames() { return {"euler", "rk4", "dopri54", "cvode-bdf", "cvode-adams"}; }

std::unique_ptr<Integrator> MakeIntegrator(std::string_view name, const IntegratorSettings& settings) {
  if (name == "euler") return std::make_unique<ExplicitEulerIntegrator>(settings.step_size);
  if (name == "rk4") return std::make_unique<RungeKutta4Integrator>(settings.step_size);
  if (name == "dopri54") {
    ErrorControlOptions options;
    options.relative_tolerance = settings.relative_tolerance;
    options.absolute_tolerance = settings.absolute_tolerance;
    options.initial_step = settings.initial_step;
    if (settings.max_step > 0) options.max_step = settings.max_step;
    return std::make_unique<DormandPrince54Integrator>(options);
  }
  if (name == "cvode-bdf" || name == "cvode-adams") {
    CvodeOptions options;
    options.method = name == "cvode-bdf" ? CvodeOptions::Method::kBdf : CvodeOptions::Method::kAdams;
    options.relative_tolerance = settings.relative_tolerance;
    options.absolute_tolerance = settings.absolute_tolerance;
    options.max_step = settings.max_step;
    options.initial_step = settings.initial_step;
    options.max_order = settings.max_order;
    options.max_error_test_failures = settings.max_error_test_failures;
    options.nonlinear_convergence_coefficient = settings.nonlinear_convergence_coefficient;
    return std::make_unique<CvodeIntegrator>(options);
  }
  std::string known;
  for (const auto& n : IntegratorNames()) known += (known.empty() ? "" : ", ") + n;
  throw std::invalid_argument("unknown integrator '" + std::string(name) + "'; known integrators: " + known);
}

}  // namespace rled
