#pragma once

namespace CLI {
class App;
}

namespace rled::apps {

/// `rled tune [SCENARIO]`: tunes the controller gains (and any numeric scenario value the
/// file's `tuning:` section names) with NLopt; writes history.csv, best.yaml,
/// convergence.png and report.md (docs/tuning.md).
void AddTuneCommand(CLI::App& app);

}  // namespace rled::apps
