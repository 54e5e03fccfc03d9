#include "rled/apps/diagram_command.h"

#include <iostream>
#include <memory>
#include <string>

#include <CLI/CLI.hpp>

#include "rled/diagrams/reference_diagram.h"
#include "rled/diagrams/scenario_yaml.h"

namespace rled::apps {

void AddDiagramCommand(CLI::App& app) {
  auto scenario_path = std::make_shared<std::string>();
  CLI::App* command = app.add_subcommand(
      "diagram", "Print the reference diagram (the paper's Fig. 6) as Graphviz dot: rled diagram | dot -Tpng > d.png");
  command->add_option("scenario", *scenario_path, "Scenario file (YAML); default: the paper's scenario");
  command->callback([scenario_path] {
    const diagrams::Scenario scenario =
        scenario_path->empty() ? diagrams::PaperScenario() : diagrams::LoadScenarioFile(*scenario_path);
    std::cout << diagrams::BuildReferenceDiagram(scenario).diagram->GetGraphvizString();
  });
}

}  // namespace rled::apps
