#pragma once
/// What `rled tune` writes (docs/tuning.md, "Output"), every file atomically (a .tmp
/// file renamed into place, so a half-written file is never left behind):
/// history.csv, best.yaml, convergence.csv (for the plot) and report.md.

#include <string>
#include <vector>

#include "rled/diagrams/scenario_run.h"
#include "rled/diagrams/tuning/evaluator.h"
#include "rled/diagrams/tuning/tuner.h"

namespace rled::tuning {

/// Writes `text` to `path` atomically.
void WriteFileAtomically(const std::string& path, const std::string& text);

/// history.csv: one row per evaluation, in history order: evaluation, phase, search, step,
/// the parameters (by key), cost, penalized_cost, the cost terms, the constraints (g_<name>),
/// feasible, failed, wall_time_s, failure (quoted). Numbers in shortest round-trip form.
std::string HistoryCsv(const TuningOutcome& outcome, const TuningSpec& spec);
/// The same without wall_time_s: what must not depend on timing (tests compare it).
std::string HistoryCsvWithoutTiming(const TuningOutcome& outcome, const TuningSpec& spec);

/// convergence.csv: evaluation, cost (penalized), best_so_far (the best entry's cost so far).
std::string ConvergenceCsv(const TuningOutcome& outcome);

/// The start's and the best's summaries of the nominal plant, for report.md.
struct ReportRuns {
  diagrams::ScenarioSummary start;
  diagrams::ScenarioSummary best;
  std::string start_error;  ///< non-empty if the start's re-run failed
  std::string best_error;
};

/// report.md: the run (algorithms, budget, evaluations, stop reason, wall time), the
/// parameters start vs best, the cost terms and constraints, and every summary metric of
/// the start (e.g. the paper's gains) against the tuned scenario.
std::string ReportMarkdown(const TuningOutcome& outcome, const TuningSpec& spec, const diagrams::Scenario& scenario,
                           const ReportRuns& runs);

}  // namespace rled::tuning
