// rled: the command-line front end. Each subcommand lives in its own *_command.cc.

#include <exception>
#include <iostream>

#include <CLI/CLI.hpp>

#include "rled/apps/demo_command.h"
#include "rled/apps/diagram_command.h"
#include "rled/apps/simulate_command.h"
#include "rled/apps/tune_command.h"

int main(int argc, char** argv) {
  CLI::App app{"rled: simulation and control of rigid-link electrically-driven arms"};
  app.require_subcommand(1);
  rled::apps::AddDemoCommand(app);
  rled::apps::AddSimulateCommand(app);
  rled::apps::AddDiagramCommand(app);
  rled::apps::AddTuneCommand(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const std::exception& e) {
    std::cerr << "rled: error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
