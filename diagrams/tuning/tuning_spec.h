#pragma once
/// What `rled tune` does (docs/tuning.md): the parameters it searches, the cost it
/// minimizes, the constraints, the NLopt algorithms, the budgets, the seed and the set of
/// plants for robust tuning. Read from the `tuning:` section of a scenario file; the rest
/// of the file is an ordinary scenario (scenario_yaml.h) that the tuner starts from.
///
/// Errors are std::invalid_argument of the form "<file>:<line>: tuning.<key path>: <what>",
/// as for scenario files, e.g.
///   tune.yaml:14: tuning.parameters.controller.phi: min must be below max, got min 1, max 0.1
///   tune.yaml:20: tuning.algorithm.global: must be one of GN_DIRECT_L, ..., got 'GN_FOO'

#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "rled/diagrams/scenario.h"

namespace rled::tuning {

/// One searched value: a numeric scenario key path ("controller.phi", or an element of a
/// vector, "motors.R[0]") with its bounds. Log-scaled parameters are searched in log(x)
/// (Φ and γ span decades); bounds must then be positive.
struct TunedParameter {
  std::string key;
  double min = 0.0;
  double max = 0.0;
  bool log_scale = false;
};

/// A weighted cost term (CostTermNames() lists the names; cost.h defines them).
struct CostTermSpec {
  std::string name;
  double weight = 1.0;
};

/// Constraints g ≤ 0 (cost.h): each is normalized, so g = 0.1 means 10 % over its bound.
struct ConstraintSpec {
  bool peak_voltage = true;                    ///< max_j peak |v_j| / V_max_j − 1 ≤ 0
  std::optional<double> reaching_time_max_s;   ///< reaching time ≤ bound (never reached: violated)
  std::optional<double> steady_e_inf_max_rad;  ///< steady max ‖e‖∞ ≤ bound
};

/// One plant of the robust set: scenario values scaled (vectors: every entry) or set.
/// E.g. scale motors.R by 1.2, set disturbances.w_R.noise.seed to 3.
struct PlantVariant {
  std::string name;
  std::vector<std::pair<std::string, double>> scale;
  std::vector<std::pair<std::string, std::string>> set;  ///< key path, YAML value text
};

enum class RobustAggregate { kMean, kWorst };

/// Robust tuning: the cost of a candidate over every plant, as mean or worst case; the
/// constraints always in the worst case. Empty `plants`: the scenario's plant only.
struct RobustSpec {
  RobustAggregate aggregate = RobustAggregate::kMean;
  std::vector<PlantVariant> plants;
};

/// NLopt algorithms (AlgorithmNames()): a global phase then a local phase, each may be
/// "none". The box is split into `searches` slabs along the first parameter; each search
/// runs the global phase on its slab and then the local phase on the whole box from the
/// best point found, with a fixed share of the budget, so the result does not depend on
/// how many threads run them.
struct AlgorithmSpec {
  std::string global = "GN_DIRECT_L";
  std::string local = "LN_BOBYQA";
  int searches = 4;
  double global_fraction = 0.4;      ///< share of each search's evaluations for the global phase
  double local_initial_step = 0.1;   ///< first step of the local phase, in units of the box width
  double local_xtol = 1e-4;          ///< local phase stops when steps shrink below this (box units)
};

struct BudgetSpec {
  int max_evaluations = 200;  ///< every simulation of a candidate counts (its plants together)
  double max_time_s = 0.0;    ///< wall time; 0: unlimited (the result then depends on timing)
};

struct TuningSpec {
  std::vector<TunedParameter> parameters;
  std::vector<CostTermSpec> cost;
  ConstraintSpec constraints;
  RobustSpec robust;
  AlgorithmSpec algorithm;
  BudgetSpec budget;
  std::uint64_t seed = 1;
  /// Algorithms without constraint support minimize cost + penalty_weight · Σ max(0, g_k).
  double penalty_weight = 100.0;
  /// The cost of a candidate whose simulation fails (diverges, NaN, integrator failure).
  double failure_cost = 1e6;
};

/// The default: λ ∈ [1, 100], Φ ∈ [1e-4, 1] (log), γ ∈ [1, 1e7] (log); cost ise_joint;
/// constraint peak voltage.
TuningSpec DefaultTuningSpec();

const std::vector<std::string>& CostTermNames();
const std::vector<std::string>& GlobalAlgorithmNames();  ///< with "none"
const std::vector<std::string>& LocalAlgorithmNames();   ///< with "none"
/// Whether NLopt's `algorithm` takes nonlinear inequality constraints (else: penalty).
bool AlgorithmSupportsConstraints(const std::string& algorithm);

/// A scenario file with its tuning section.
struct TuningProblem {
  diagrams::Scenario scenario;
  TuningSpec spec;
};

/// Parses the scenario (every key but `tuning`) and its `tuning:` section (absent:
/// DefaultTuningSpec()); keys the section leaves out keep DefaultTuningSpec()'s values.
/// A relative robot.file or motors.file is taken from `directory`
/// (diagrams::ScenarioYamlOptions::directory; empty: the working directory).
TuningProblem ParseTuningYaml(const std::string& text, const std::string& file_name = "<tuning>",
                              const std::string& directory = {});
/// Reads the file at `path`; as for LoadScenarioFile, relative robot and motors files are
/// found beside it, so every shipped scenario is a tuning file as it stands.
TuningProblem LoadTuningFile(const std::string& path);

/// The spec as a `tuning:` YAML section (ParseTuningYaml reads it back).
std::string TuningSpecToYaml(const TuningSpec& spec);

/// Checks what does not need the scenario: names, bound order, budgets. Throws
/// std::invalid_argument "tuning.<key>: <what>". ParameterSpace checks the rest.
void ValidateTuningSpec(const TuningSpec& spec);

}  // namespace rled::tuning
