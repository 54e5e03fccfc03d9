#pragma once
/// The cost terms and constraints of one simulated run (docs/tuning.md, "Cost and
/// constraints"). Integrals use the trapezoidal rule over the logged samples
/// (Scenario::log_period_s) of the whole run, t ∈ [0, duration_s].
///
/// | term            | value                                                     | unit     |
/// |-----------------|-----------------------------------------------------------|----------|
/// | ise_joint       | ∫ Σ_j e_j² dt                                              | rad²·s   |
/// | itae_joint      | ∫ t Σ_j |e_j| dt                                           | rad·s²   |
/// | ise_position    | ∫ ‖p_E − p_Ed‖² dt                                         | mm²·s    |
/// | itae_position   | ∫ t ‖p_E − p_Ed‖ dt                                        | mm·s²    |
/// | voltage_effort  | ∫ Σ_j (v_j / V_max,j)² dt                                  | s        |
/// | chattering      | the summary's chattering index Σ_j TV(v_j)/T               | V/s      |
/// | reaching_time   | the summary's reaching time (never reached: duration_s)   | s        |
/// | steady_e_inf    | max ‖e‖∞ over t ≥ steady_from_s                            | rad      |
///
/// Constraints g ≤ 0, normalized:
///   peak_voltage  max_j peak|v_j| / V_max,j − 1
///   reaching_time (t_reach − bound) / bound   (never reached: 1 + duration_s / bound)
///   steady_e_inf  (max ‖e‖∞ − bound) / bound

#include <string>
#include <vector>

#include "rled/diagrams/scenario.h"
#include "rled/diagrams/scenario_run.h"
#include "rled/diagrams/tuning/tuning_spec.h"

namespace rled::tuning {

/// The names of the enabled constraints of `spec`, in the order of CostValues::constraints.
std::vector<std::string> ConstraintNames(const ConstraintSpec& spec);

struct CostValues {
  std::vector<double> terms;        ///< per spec.cost entry, unweighted
  std::vector<double> constraints;  ///< per ConstraintNames(spec.constraints)
  double cost = 0.0;                ///< Σ weight · term
};

/// One cost term of a run (names: CostTermNames()). Throws std::invalid_argument for an
/// unknown name.
double CostTerm(const std::string& name, const diagrams::Scenario& scenario, const diagrams::ScenarioResult& result);

/// The cost terms and constraints of a run.
CostValues ComputeCost(const TuningSpec& spec, const diagrams::Scenario& scenario,
                       const diagrams::ScenarioResult& result);

}  // namespace rled::tuning
