#include "rled/diagrams/tuning/evaluator.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <exception>
#include <limits>
#include <stdexcept>

#include "rled/diagrams/desired_motion_table.h"
#include "rled/diagrams/scenario_run.h"

namespace rled::tuning {

diagrams::Scenario ApplyPlant(const diagrams::Scenario& base, const PlantVariant& plant) {
  diagrams::Scenario s = base;
  for (const auto& [key, factor] : plant.scale) s = ScaleScenarioValue(s, key, factor);
  if (!plant.set.empty()) s = SetScenarioValues(s, plant.set);
  return s;
}

Evaluator::Evaluator(diagrams::Scenario scenario, TuningSpec spec)
    : scenario_(std::move(scenario)), spec_(std::move(spec)), space_(spec_.parameters, scenario_) {
  ValidateTuningSpec(spec_);
  for (std::size_t i = 0; i < spec_.robust.plants.size(); ++i) {
    const PlantVariant& plant = spec_.robust.plants[i];
    try {
      ApplyPlant(scenario_, plant);
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument("tuning.robust.plants[" + std::to_string(i) + "] ('" + plant.name + "'): " + e.what());
    }
  }
  if (scenario_.log_period_s > 0) {
    try {
      desired_motion_ = diagrams::RecordDesiredMotion(scenario_);
    } catch (const SimulationError&) {
      desired_motion_ = nullptr;
    }
  }
}

std::vector<std::string> Evaluator::plant_names() const {
  if (spec_.robust.plants.empty()) return {"nominal"};
  std::vector<std::string> names;
  for (const PlantVariant& p : spec_.robust.plants) names.push_back(p.name);
  return names;
}

diagrams::Scenario Evaluator::ScenarioFor(const std::vector<double>& parameters) const {
  return space_.Apply(scenario_, parameters);
}

EvaluationResult Evaluator::Evaluate(const std::vector<double>& parameters) const {
  const auto start = std::chrono::steady_clock::now();
  EvaluationResult out;
  out.parameters = parameters;
  const std::size_t num_constraints = ConstraintNames(spec_.constraints).size();
  const std::vector<PlantVariant> nominal = {PlantVariant{"nominal", {}, {}}};
  const std::vector<PlantVariant>& plants = spec_.robust.plants.empty() ? nominal : spec_.robust.plants;
  std::vector<CostValues> values;
  std::string plant_name;
  try {
    const diagrams::Scenario candidate = space_.Apply(scenario_, parameters);
    for (const PlantVariant& plant : plants) {
      plant_name = plant.name;
      const diagrams::Scenario s = ApplyPlant(candidate, plant);
      diagrams::RunOptions run_options;
      if (desired_motion_ && diagrams::SameDesiredMotion(s, scenario_)) run_options.desired_motion = desired_motion_;
      const diagrams::ScenarioResult result = diagrams::RunScenario(s, run_options);
      values.push_back(ComputeCost(spec_, s, result));
      if (!std::isfinite(values.back().cost)) throw std::runtime_error("the cost is not finite");
    }
  } catch (const std::exception& e) {
    out.failed = true;
    out.failure = (plants.size() > 1 ? "plant '" + plant_name + "': " : std::string()) + e.what();
  }
  if (out.failed) {
    out.terms.assign(spec_.cost.size(), std::numeric_limits<double>::quiet_NaN());
    out.constraints.assign(num_constraints, 1.0);
    out.cost = spec_.failure_cost;
    out.penalized_cost = spec_.failure_cost;
  } else {
    // Mean: every term averaged; worst: the terms of the plant with the highest cost.
    out.terms.assign(spec_.cost.size(), 0.0);
    if (spec_.robust.aggregate == RobustAggregate::kMean) {
      for (const CostValues& v : values) {
        for (std::size_t k = 0; k < v.terms.size(); ++k) out.terms[k] += v.terms[k] / static_cast<double>(values.size());
        out.cost += v.cost / static_cast<double>(values.size());
      }
    } else {
      const auto worst = std::max_element(values.begin(), values.end(),
                                          [](const CostValues& a, const CostValues& b) { return a.cost < b.cost; });
      out.terms = worst->terms;
      out.cost = worst->cost;
    }
    out.constraints.assign(num_constraints, -std::numeric_limits<double>::infinity());
    for (const CostValues& v : values) {
      for (std::size_t k = 0; k < num_constraints; ++k) out.constraints[k] = std::max(out.constraints[k], v.constraints[k]);
    }
    double violation = 0.0;
    for (double g : out.constraints) violation += std::max(0.0, g);
    out.feasible = violation == 0.0;
    out.penalized_cost = out.cost + spec_.penalty_weight * violation;
  }
  out.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return out;
}

}  // namespace rled::tuning
