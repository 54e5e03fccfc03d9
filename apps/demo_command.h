#pragma once

#include <string>

namespace CLI {
class App;
}

namespace rled::apps {

/// `rled demo`: the pendulum under PD control (the framework's smoke job until the
/// paper's reference diagram exists). Registers the subcommand and its options.
void AddDemoCommand(CLI::App& app);

}  // namespace rled::apps
