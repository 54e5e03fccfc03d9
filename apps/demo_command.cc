#include "rled/apps/demo_command.h"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "rled/apps/gnuplot_figure.h"
#include "rled/diagrams/pendulum_demo.h"
#include "rled/framework/error.h"
#include "rled/framework/integrators/integrator_factory.h"

namespace rled::apps {
namespace {

struct DemoArguments {
  diagrams::PendulumDemoOptions demo;
  std::string out_dir = "out/demo";
  std::string integrator = "dopri54";
  IntegratorSettings settings;
  bool print_dot = false;
};

int RunDemo(const DemoArguments& args) {
  if (args.print_dot) {
    std::cout << diagrams::BuildPendulumDemo(args.demo)->GetGraphvizString();
    return 0;
  }
  diagrams::PendulumDemoResult result;
  try {
    result = diagrams::RunPendulumDemo(args.demo, MakeIntegrator(args.integrator, args.settings), args.out_dir);
  } catch (const SimulationError& e) {
    std::cerr << "rled demo: simulation failed at t = " << e.time() << " s: " << e.what()
              << "\n  what was logged is in " << args.out_dir << "/timeseries.csv\n";
    return 2;
  }
  const SimulatorStatistics& s = result.statistics;
  nlohmann::ordered_json summary = {
      {"final_angle_rad", result.final_angle_rad},
      {"final_error_rad", result.final_error_rad},
      {"overshoot_rad", result.overshoot_rad},
      {"settling_time_s", result.settling_time_s},
      {"peak_torque_Nm", result.peak_torque_Nm},
      {"integrator",
       {{"name", s.integrator}, {"steps", s.steps}, {"rejected_steps", s.rejected_steps},
        {"derivative_evaluations", s.derivative_evaluations}}},
      {"wall_time_s", s.wall_time_s},
      {"realtime_factor", s.realtime_factor()},
  };
  const std::string summary_path = args.out_dir + "/summary.json";
  {
    std::ofstream out(summary_path + ".tmp");
    out << summary.dump(2) << "\n";
  }
  std::filesystem::rename(summary_path + ".tmp", summary_path);

  const std::string png_path = args.out_dir + "/pendulum.png";
  std::string why;
  const bool figure = RenderCsvFigure(result.csv_path, png_path, "Pendulum under PD control with gravity feedforward and torque limit",
                                      {{"angle", "rad", {"theta"}},
                                       {"angular velocity", "rad/s", {"theta_dot"}},
                                       {"torque (saturated)", "N m", {"torque"}}},
                                      &why);
  std::printf("rled demo: pendulum %.3f -> %.3f rad under PD + gravity feedforward (kp %.1f, kd %.1f, |torque| <= %.1f N m)\n",
              args.demo.initial_angle_rad, args.demo.target_angle_rad, args.demo.kp, args.demo.kd,
              args.demo.torque_limit_Nm);
  std::printf("  final error      %.3e rad\n  overshoot        %.4f rad\n  settling (2 %%)   %.3f s\n"
              "  peak torque      %.3f N m\n",
              result.final_error_rad, result.overshoot_rad, result.settling_time_s, result.peak_torque_Nm);
  std::printf("  integrator       %s: %ld steps, %ld rejected, %ld derivative evaluations\n", s.integrator.c_str(),
              s.steps, s.rejected_steps, s.derivative_evaluations);
  std::printf("  wall time        %.4f s (%.0fx real time)\n", s.wall_time_s, s.realtime_factor());
  std::printf("  wrote            %s, %s%s\n", result.csv_path.c_str(), summary_path.c_str(),
              figure ? (", " + png_path).c_str() : "");
  if (!figure) std::fprintf(stderr, "rled demo: warning: %s\n", why.c_str());
  return 0;
}

}  // namespace

void AddDemoCommand(CLI::App& app) {
  auto args = std::make_shared<DemoArguments>();
  CLI::App* demo = app.add_subcommand("demo", "Run the pendulum + PD demo diagram (framework smoke job)");
  demo->add_option("--out", args->out_dir, "Output directory")->capture_default_str();
  demo->add_option("--integrator", args->integrator, "Integrator")
      ->check(CLI::IsMember(IntegratorNames()))
      ->capture_default_str();
  demo->add_option("--step", args->settings.step_size, "Step size for fixed-step integrators (s)")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  demo->add_option("--rtol", args->settings.relative_tolerance, "Relative tolerance")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  demo->add_option("--atol", args->settings.absolute_tolerance, "Absolute tolerance")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  demo->add_option("--duration", args->demo.duration_s, "Simulated time (s)")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  demo->add_option("--target", args->demo.target_angle_rad, "Target angle (rad)")->capture_default_str();
  demo->add_option("--kp", args->demo.kp, "Proportional gain (N m/rad)")->capture_default_str();
  demo->add_option("--kd", args->demo.kd, "Derivative gain (N m s/rad)")->capture_default_str();
  demo->add_flag("--dot", args->print_dot, "Print the diagram as Graphviz dot and exit");
  demo->callback([args] {
    const int status = RunDemo(*args);
    if (status != 0) throw CLI::RuntimeError(status);
  });
}

}  // namespace rled::apps
