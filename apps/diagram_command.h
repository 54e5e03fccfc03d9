#pragma once

namespace CLI {
class App;
}

namespace rled::apps {

/// `rled diagram [SCENARIO]`: prints the scenario's reference diagram as Graphviz dot.
void AddDiagramCommand(CLI::App& app);

}  // namespace rled::apps
