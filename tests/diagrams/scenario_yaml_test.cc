#include "rled/diagrams/scenario_yaml.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <string>
#include <vector>

#include "rled/framework/number_format.h"
#include "rled/tests/diagrams/n_joint_arm.h"

namespace rled::diagrams {
namespace {

using ::testing::MatchesRegex;
using ::testing::ThrowsMessage;

const std::string kPaperYaml = std::string(RLED_SOURCE_DIR) + "/diagrams/scenarios/paper.yaml";

std::string JoinLines(const std::vector<std::string>& lines) {
  std::string out;
  for (const auto& l : lines) out += l + "\n";
  return out;
}

TEST(ScenarioYamlTest, ShippedPaperFileIsPaperScenarioExactlyAndComplete) {
  // require_every_key: every value comes from the file, none from the base.
  ScenarioYamlOptions strict;
  strict.require_every_key = true;
  const Scenario from_file = LoadScenarioFile(kPaperYaml, Scenario{}, strict);
  EXPECT_TRUE(from_file == PaperScenario()) << JoinLines(ScenarioDifferences(from_file, PaperScenario()));
}

TEST(ScenarioYamlTest, PaperScenarioIsModelSection4) {
  const Scenario s = PaperScenario();
  EXPECT_EQ(s.controller.law, controllers::SlidingModeLaw::kAsmcBoundaryLayer);
  EXPECT_FALSE(s.controller.use_reference_jerk);
  EXPECT_EQ(s.controller.lambda, 10.0);
  EXPECT_EQ(s.controller.phi, 0.01);
  EXPECT_EQ(s.controller.gamma, 1e4);
  EXPECT_EQ(s.controller.beta_hat_initial, 0.0);
  EXPECT_EQ(s.controller.model, controllers::ControllerModel::kBackEmfConsistent);
  EXPECT_EQ(s.controller.input_matrix_error_amplitude, 0.4);
  EXPECT_FALSE(s.controller.clip_voltage);
  EXPECT_EQ(s.arm_disturbance.frequency, 10.0);
  EXPECT_EQ(s.motor_disturbance.frequency, 5.0);
  EXPECT_EQ(s.arm_disturbance.amplitude, Eigen::VectorXd::Ones(6));
  EXPECT_EQ(s.ik_solution, 2);
  EXPECT_FALSE(s.initial.q.has_value());
  EXPECT_EQ(s.duration_s, 8.0);
  EXPECT_EQ(s.steady_from_s, 3.0);
  EXPECT_EQ(s.integrator, "cvode-bdf");
}

TEST(ScenarioYamlTest, SaveThenLoadIsTheIdentity) {
  Scenario s = PaperScenario();
  s.controller.phi = 0.0123456789012345;
  s.controller.model = controllers::ControllerModel::kBackEmfLiteral;
  s.initial.q = manipulator::Vector6d::Constant(0.1 / 3);
  s.arm_disturbance.noise = true;
  s.arm_disturbance.noise_options.rms = Eigen::VectorXd::Constant(6, 0.2);
  s.arm_disturbance.noise_options.seed = 12345678901234ull;
  s.trajectory.kind = "segments";
  s.trajectory.segments = trajectories::PaperTrajectory().segments();
  s.output.directory = "out/with \"quotes\"";
  s.controller_type = ControllerType::kComputedTorque;
  s.pid.kp[2] = 123.456;
  s.pid.back_emf_feedforward = false;
  s.computed_torque.kd = 33.3;
  s.motor_disturbance.noise = true;
  s.motor_disturbance.noise_options.f_max_hz = 25.5;
  s.controller.sample_period = 1e-4;
  s.controller.clip_voltage = true;
  const Scenario back = ParseScenarioYaml(ScenarioToYaml(s), "saved.yaml", Scenario{}, {.require_every_key = true});
  EXPECT_TRUE(back == s) << JoinLines(ScenarioDifferences(back, s)) << ScenarioToYaml(s);
  EXPECT_FALSE(back == PaperScenario());
  EXPECT_THAT(ScenarioDifferences(back, PaperScenario()), ::testing::Contains(::testing::HasSubstr("controller.phi")));
}

TEST(ScenarioYamlTest, AFileChangesOnlyWhatItGives) {
  const Scenario s = ParseScenarioYaml("controller:\n  phi: 0.02\nduration_s: 1.5\nsteady_from_s: 1\n", "small.yaml");
  EXPECT_EQ(s.controller.phi, 0.02);
  EXPECT_EQ(s.duration_s, 1.5);
  Scenario expected = PaperScenario();
  expected.controller.phi = 0.02;
  expected.duration_s = 1.5;
  expected.steady_from_s = 1.0;
  EXPECT_TRUE(s == expected) << JoinLines(ScenarioDifferences(s, expected));
}

TEST(ScenarioYamlTest, UnknownKeyNamesFileLineAndKey) {
  EXPECT_THAT([] { ParseScenarioYaml("name: x\ncontroller:\n  lambda: 10\n  lamda: 3\n", "typo.yaml"); },
              ThrowsMessage<std::invalid_argument>(
                  MatchesRegex("typo.yaml:4: controller.lamda: unknown key \\(known here: .*lambda.*\\)")));
  EXPECT_THAT([] { ParseScenarioYaml("durations: 3\n", "top.yaml"); },
              ThrowsMessage<std::invalid_argument>(MatchesRegex("top.yaml:1: durations: unknown key.*")));
}

TEST(ScenarioYamlTest, WrongTypeNamesFileLineAndKey) {
  EXPECT_THAT([] { ParseScenarioYaml("name: x\n\nduration_s: long\n", "type.yaml"); },
              ThrowsMessage<std::invalid_argument>(
                  MatchesRegex("type.yaml:3: duration_s: must be a number, got 'long'")));
  EXPECT_THAT([] { ParseScenarioYaml("controller:\n  clip_voltage: 3\n", "bool.yaml"); },
              ThrowsMessage<std::invalid_argument>(
                  MatchesRegex("bool.yaml:2: controller.clip_voltage: must be true or false, got '3'")));
  EXPECT_THAT([] { ParseScenarioYaml("motors:\n  R: [1, 2, 3]\n", "size.yaml"); },
              ThrowsMessage<std::invalid_argument>(MatchesRegex("size.yaml:2: motors.R: must have 6 entries \\(one per joint of the robot\\), got 3")));
  EXPECT_THAT([] { ParseScenarioYaml("controller:\n  law: fuzzy\n", "enum.yaml"); },
              ThrowsMessage<std::invalid_argument>(MatchesRegex(
                  "enum.yaml:2: controller.law: must be one of smc, asmc, asmc-boundary-layer, got 'fuzzy'")));
}

TEST(ScenarioYamlTest, MissingValueNamesFileLineAndKey) {
  EXPECT_THAT([] { ParseScenarioYaml("controller:\n  lambda: 10\n  gamma:\n", "missing.yaml"); },
              ThrowsMessage<std::invalid_argument>(MatchesRegex("missing.yaml:3: controller.gamma: missing value")));
  // A segment has no defaults: every field is required.
  EXPECT_THAT(
      [] {
        ParseScenarioYaml("trajectory:\n  kind: segments\n  segments:\n    - hold:\n        position: [0.4, 0, 0.3]\n"
                          "        rotation: [[1, 0, 0], [0, -1, 0], [0, 0, -1]]\n",
                          "segment.yaml");
      },
      ThrowsMessage<std::invalid_argument>(
          MatchesRegex("segment.yaml:5: trajectory.segments\\[0\\].hold.duration: missing.*")));
  // A complete file must give every key.
  EXPECT_THAT([] { ParseScenarioYaml("name: x\n", "short.yaml", Scenario{}, {.require_every_key = true}); },
              ThrowsMessage<std::invalid_argument>(MatchesRegex("short.yaml:1: robot: missing.*")));
}

TEST(ScenarioYamlTest, OutOfRangeValueNamesFileLineAndKey) {
  EXPECT_THAT([] { ParseScenarioYaml("name: paper\n\n\n\n\n\n\n\n\n\n\ncontroller:\n  phi: -1\n", "paper.yaml"); },
              ThrowsMessage<std::invalid_argument>(
                  MatchesRegex("paper.yaml:13: controller.phi: must be positive, got -1")));
  EXPECT_THAT([] { ParseScenarioYaml("ik:\n  solution: 9\n", "ik.yaml"); },
              ThrowsMessage<std::invalid_argument>(MatchesRegex("ik.yaml:2: ik.solution: must be in 1..8, got 9")));
  EXPECT_THAT([] { ParseScenarioYaml("motors:\n  L: [1, 1, 1, 1, -2, 1]\n", "l.yaml"); },
              ThrowsMessage<std::invalid_argument>(
                  MatchesRegex("l.yaml:2: motors.L\\[4\\]: must be positive, got -2")));
  EXPECT_THAT([] { ParseScenarioYaml("duration_s: 2\nsteady_from_s: 3\n", "steady.yaml"); },
              ThrowsMessage<std::invalid_argument>(
                  MatchesRegex("steady.yaml: scenario: steady_from_s: must be below duration_s = 2, got 3")));
}

// controller.type and the baselines' gains (baselines to compare the ASMC against).
TEST(ScenarioYamlTest, ControllerTypeAndBaselineGainsAreRead) {
  const Scenario pid = ParseScenarioYaml(
      "controller:\n  type: pid\n  pid:\n    kp: [1, 2, 3, 4, 5, 6]\n    back_emf_feedforward: false\n", "pid.yaml");
  EXPECT_EQ(pid.controller_type, ControllerType::kPid);
  EXPECT_EQ(pid.pid.kp, (Eigen::VectorXd(6) << 1, 2, 3, 4, 5, 6).finished());
  EXPECT_EQ(pid.pid.ki, PidSpec{}.ki);  // from the base
  EXPECT_FALSE(pid.pid.back_emf_feedforward);
  const Scenario ctc = ParseScenarioYaml(
      "controller:\n  type: computed_torque\n  computed_torque:\n    kp: 900\n    kd: 60\n    current_gain: 5\n",
      "ctc.yaml");
  EXPECT_EQ(ctc.controller_type, ControllerType::kComputedTorque);
  EXPECT_EQ(ctc.computed_torque.kp, 900.0);
  EXPECT_EQ(ctc.computed_torque.kd, 60.0);
  EXPECT_EQ(ctc.computed_torque.current_gain, 5.0);
  EXPECT_EQ(PaperScenario().controller_type, ControllerType::kAsmc);
  EXPECT_THAT(ScenarioToYaml(ctc), ::testing::HasSubstr("type: computed_torque"));
}

TEST(ScenarioYamlTest, ControllerOptionsDisturbanceNoiseAndSamplingAreRead) {
  const Scenario s = ParseScenarioYaml(
      "disturbances:\n  w_A:\n    noise:\n      enabled: true\n      rms: [0.5, 0.5, 0.5, 0.1, 0.1, 0.1]\n"
      "      f_max_hz: 50\n      seed: 7\ncontroller:\n  model: full\n  input_matrix_error_amplitude: 0.2\n"
      "  input_matrix_error_frequency: 3\n  clip_voltage: true\n  sample_period: 1.0e-3\n",
      "options.yaml");
  EXPECT_TRUE(s.motor_disturbance.noise);
  EXPECT_EQ(s.motor_disturbance.noise_options.rms[3], 0.1);
  EXPECT_EQ(s.motor_disturbance.noise_options.f_max_hz, 50.0);
  EXPECT_EQ(s.motor_disturbance.noise_options.seed, 7u);
  EXPECT_FALSE(s.arm_disturbance.noise);
  EXPECT_EQ(s.controller.model, controllers::ControllerModel::kFull);
  EXPECT_EQ(s.controller.input_matrix_error_amplitude, 0.2);
  EXPECT_EQ(s.controller.input_matrix_error_frequency, 3.0);
  EXPECT_TRUE(s.controller.clip_voltage);
  EXPECT_EQ(s.controller.sample_period, 1e-3);
  for (const char* model : {"none", "back-emf-consistent", "back-emf-literal", "full"}) {
    EXPECT_NO_THROW(ParseScenarioYaml(std::string("controller:\n  model: ") + model + "\n", "m.yaml")) << model;
  }
}

TEST(ScenarioYamlTest, BadControllerAndDisturbanceKeysNameFileLineAndKey) {
  EXPECT_THAT([] { ParseScenarioYaml("controller:\n  type: lqr\n", "type.yaml"); },
              ThrowsMessage<std::invalid_argument>(MatchesRegex(
                  "type.yaml:2: controller.type: must be one of asmc, pid, computed_torque, got 'lqr'")));
  EXPECT_THAT([] { ParseScenarioYaml("controller:\n  type: pid\n  pid:\n    kp: [1, 2, 3]\n", "kp.yaml"); },
              ThrowsMessage<std::invalid_argument>(
                  MatchesRegex("kp.yaml:4: controller.pid.kp: must have 6 entries \\(one per joint of the robot\\), got 3")));
  EXPECT_THAT([] { ParseScenarioYaml("controller:\n  pid:\n    ki: [1, 1, 1, -1, 1, 1]\n", "ki.yaml"); },
              ThrowsMessage<std::invalid_argument>(
                  MatchesRegex("ki.yaml:3: controller.pid.ki\\[3\\]: must be >= 0, got -1")));
  EXPECT_THAT([] { ParseScenarioYaml("controller:\n  pid:\n    kdd: [1, 1, 1, 1, 1, 1]\n", "kdd.yaml"); },
              ThrowsMessage<std::invalid_argument>(
                  MatchesRegex("kdd.yaml:3: controller.pid.kdd: unknown key \\(known here: .*kd.*\\)")));
  EXPECT_THAT([] { ParseScenarioYaml("controller:\n  computed_torque:\n    current_gain: -2\n", "kc.yaml"); },
              ThrowsMessage<std::invalid_argument>(
                  MatchesRegex("kc.yaml:3: controller.computed_torque.current_gain: must be >= 0, got -2")));
  EXPECT_THAT([] { ParseScenarioYaml("controller:\n  model: exact\n", "model.yaml"); },
              ThrowsMessage<std::invalid_argument>(MatchesRegex(
                  "model.yaml:2: controller.model: must be one of none, back-emf-consistent, back-emf-literal, full, "
                  "got 'exact'")));
  EXPECT_THAT([] { ParseScenarioYaml("controller:\n  input_matrix_error_amplitude: 1.5\n", "amp.yaml"); },
              ThrowsMessage<std::invalid_argument>(MatchesRegex(
                  "amp.yaml:2: controller.input_matrix_error_amplitude: must be in \\(-1, 1\\).*, got 1.5")));
  EXPECT_THAT([] { ParseScenarioYaml("controller:\n  sample_period: -1e-3\n", "ts.yaml"); },
              ThrowsMessage<std::invalid_argument>(
                  MatchesRegex("ts.yaml:2: controller.sample_period: must be >= 0, got -0.001")));
  EXPECT_THAT([] { ParseScenarioYaml("disturbances:\n  w_R:\n    noise:\n      rms: [1, 1]\n", "rms.yaml"); },
              ThrowsMessage<std::invalid_argument>(
                  MatchesRegex("rms.yaml:4: disturbances.w_R.noise.rms: must have 6 entries \\(one per joint of the robot\\), got 2")));
  EXPECT_THAT([] { ParseScenarioYaml("disturbances:\n  w_A:\n    noise:\n      seed: many\n", "seed.yaml"); },
              ThrowsMessage<std::invalid_argument>(
                  MatchesRegex("seed.yaml:4: disturbances.w_A.noise.seed: must be an integer, got 'many'")));
  EXPECT_THAT(
      [] {
        ParseScenarioYaml("disturbances:\n  w_A:\n    noise:\n      enabled: true\n      f_min_hz: 20\n"
                          "      f_max_hz: 10\n",
                          "band.yaml");
      },
      ThrowsMessage<std::invalid_argument>(MatchesRegex(
          "band.yaml: scenario: disturbances.w_A.noise.f_min_hz: must be below f_max_hz = 10, got 20")));
}

TEST(ScenarioYamlTest, CvodeOrderAndErrorTestFailuresAreReadAndChecked) {
  const Scenario s = ParseScenarioYaml("integrator:\n  max_order: 2\n  max_error_test_failures: 9\n", "cv.yaml");
  EXPECT_EQ(s.integrator_settings.max_order, 2);
  EXPECT_EQ(s.integrator_settings.max_error_test_failures, 9);
  EXPECT_EQ(PaperScenario().integrator_settings.max_error_test_failures, 20);
  EXPECT_EQ(PaperScenario().integrator_settings.nonlinear_convergence_coefficient, 0.02);
  EXPECT_EQ(ParseScenarioYaml("integrator:\n  nonlinear_convergence_coefficient: 0\n", "nl.yaml")
                .integrator_settings.nonlinear_convergence_coefficient,
            0.0);
  EXPECT_THAT([] { ParseScenarioYaml("integrator:\n  nonlinear_convergence_coefficient: 2\n", "nl.yaml"); },
              ThrowsMessage<std::invalid_argument>(MatchesRegex(
                  "nl.yaml:2: integrator.nonlinear_convergence_coefficient: must be in \\[0, 1\\].*, got 2")));
  EXPECT_THAT(ScenarioToYaml(s), ::testing::HasSubstr("max_error_test_failures: 9"));
  EXPECT_THAT([] { ParseScenarioYaml("integrator:\n  max_error_test_failures: 0\n", "nef.yaml"); },
              ThrowsMessage<std::invalid_argument>(
                  MatchesRegex("nef.yaml:2: integrator.max_error_test_failures: must be in 1..1000, got 0")));
  EXPECT_THAT([] { ParseScenarioYaml("integrator:\n  max_order: 9\n", "ord.yaml"); },
              ThrowsMessage<std::invalid_argument>(
                  MatchesRegex("ord.yaml: scenario: integrator.max_order: must be in 0..5 for cvode-bdf \\(0: 5\\), "
                               "got 9")));
  EXPECT_THAT([] { ParseScenarioYaml("integrator:\n  max_order: -1\n", "neg.yaml"); },
              ThrowsMessage<std::invalid_argument>(
                  MatchesRegex("neg.yaml:2: integrator.max_order: must be in 0..12 .*, got -1")));
  EXPECT_THAT([] { ParseScenarioYaml("integrator:\n  nonlinear_convergence_coefficient: .nan\n", "nan.yaml"); },
              ThrowsMessage<std::invalid_argument>(
                  MatchesRegex("nan.yaml:2: integrator.nonlinear_convergence_coefficient: must be in \\[0, 1\\].*, got .nan")));
  EXPECT_NO_THROW(ParseScenarioYaml("integrator:\n  name: cvode-adams\n  max_order: 9\n", "adams.yaml"));
}

TEST(ScenarioYamlTest, PlantFactorsAreReadAndChecked) {
  const Scenario s = ParseScenarioYaml("plant:\n  link_mass_scale: [1.2, 1.2, 1.2, 1.2, 1.2, 0.8]\n", "p.yaml");
  EXPECT_EQ(s.plant.link_mass_scale[5], 0.8);
  EXPECT_EQ(s.plant.motor_R_scale, Eigen::VectorXd::Ones(6));
  EXPECT_THAT(ScenarioToYaml(s), ::testing::HasSubstr("link_mass_scale: [1.2, 1.2, 1.2, 1.2, 1.2, 0.8]"));
  EXPECT_THAT([] { ParseScenarioYaml("plant:\n  motor_R_scale: [1, 1, 0, 1, 1, 1]\n", "zero.yaml"); },
              ThrowsMessage<std::invalid_argument>(
                  MatchesRegex("zero.yaml:2: plant\\.motor_R_scale\\[2\\]: must be positive, got 0")));
  EXPECT_THAT([] { ParseScenarioYaml("plant:\n  motor_K_t_scale: [1, 1]\n", "short.yaml"); },
              ThrowsMessage<std::invalid_argument>(MatchesRegex("short.yaml:2: plant\\.motor_K_t_scale: must have 6 entries \\(one per joint of the robot\\), got 2")));
  EXPECT_THAT([] { ParseScenarioYaml("plant:\n  link_mass: [1, 1, 1, 1, 1, 1]\n", "typo.yaml"); },
              ThrowsMessage<std::invalid_argument>(MatchesRegex("typo.yaml:2: plant\\.link_mass: unknown key \\(known here: link_mass_scale, .*")));
}

// The typed setter against a second formulation: the same value given in a file (a
// nested mapping down to the key, read over the same base by the loader), which is how
// the tuner set values before it had the setter.
std::string FileSetting(const Scenario& base, const std::string& key, const std::string& value_text) {
  std::string path = key, value = value_text;
  if (key.back() == ']') {  // one entry of a list: the file gives the whole list
    const std::size_t bracket = key.rfind('[');
    path = key.substr(0, bracket);
    const std::size_t index = std::stoul(key.substr(bracket + 1));
    std::string list;
    for (const auto& [k, text] : FlattenScenario(base)) {
      if (k == path) list = text.substr(1, text.size() - 2);  // without [ ]
    }
    std::vector<std::string> entries;
    for (std::size_t start = 0;;) {
      const std::size_t comma = list.find(", ", start);
      entries.push_back(list.substr(start, comma - start));
      if (comma == std::string::npos) break;
      start = comma + 2;
    }
    entries.at(index) = value_text;
    value = "[";
    for (std::size_t i = 0; i < entries.size(); ++i) value += (i ? ", " : "") + entries[i];
    value += "]";
  }
  std::string text, indent;
  for (std::size_t start = 0;;) {
    const std::size_t dot = path.find('.', start);
    text += indent + path.substr(start, dot - start) + ":";
    if (dot == std::string::npos) break;
    text += "\n";
    indent += "  ";
    start = dot + 1;
  }
  return text + " " + value + "\n";
}

Scenario RichScenario() {
  Scenario s = PaperScenario();
  s.initial.q = manipulator::Vector6d::Constant(0.1 / 3);
  s.trajectory.kind = "segments";
  s.trajectory.segments = trajectories::PaperTrajectory().segments();
  return s;
}

TEST(ScenarioYamlTest, TypedSetterGivesWhatAFileGivesForEveryNumericKey) {
  const Scenario base = RichScenario();
  const std::vector<std::string> keys = ScenarioNumberKeys(base);
  ASSERT_GT(keys.size(), 150u);
  int compared = 0, segment_keys = 0;
  for (const std::string& key : keys) {
    SCOPED_TRACE(key);
    const double old_value = GetScenarioNumber(base, key);
    // A new value every key accepts: whole numbers (seeds, orders, counts) stay whole.
    // An infinite limit (motors.I_max: none) gets a finite one.
    const double value = !std::isfinite(old_value) ? 5.0
                         : (old_value == std::floor(old_value) && std::abs(old_value) <= 100) ? old_value + 1
                                                                                              : old_value * 1.25;
    Scenario set = base;
    SetScenarioNumber(set, key, value);
    EXPECT_EQ(GetScenarioNumber(set, key), value);
    // Exactly this key changed (a list's entry: only that list).
    const std::string field = key.back() == ']' ? key.substr(0, key.rfind('[')) : key;
    const std::vector<std::string> differences = ScenarioDifferences(set, base);
    ASSERT_EQ(differences.size(), 1u) << JoinLines(differences);
    EXPECT_EQ(differences[0].substr(0, field.size() + 1), field + ":");
    if (key.rfind("trajectory.segments[", 0) == 0) {
      ++segment_keys;  // a file replaces the whole list of segments: no one-key file
      continue;
    }
    const std::string file = FileSetting(base, key, FormatNumber(value));
    const Scenario from_file = ParseScenarioYaml(file, "set.yaml", base);
    EXPECT_TRUE(set == from_file) << file << JoinLines(ScenarioDifferences(set, from_file));
    ++compared;
  }
  EXPECT_GT(segment_keys, 10);
  EXPECT_GE(compared, 150);  // every other number of the file format
}

TEST(ScenarioYamlTest, TypedSetterOfEachKindOfKey) {
  const Scenario base = RichScenario();
  struct Case {
    const char* key;
    double value;
  };
  // A double, an int, a 64-bit seed, an entry of a list, of initial.q, of a segment.
  for (const Case& c : {Case{"controller.phi", 0.02}, Case{"ik.solution", 5}, Case{"integrator.max_order", 3},
                        Case{"disturbances.w_R.noise.seed", 12345678901234.0}, Case{"motors.R[2]", 1.5},
                        Case{"initial.q[4]", -0.25}, Case{"plant.link_mass_scale[5]", 0.8}}) {
    SCOPED_TRACE(c.key);
    Scenario set = base;
    SetScenarioNumber(set, c.key, c.value);
    const Scenario from_file = ParseScenarioYaml(FileSetting(base, c.key, FormatNumber(c.value)), "k.yaml", base);
    EXPECT_TRUE(set == from_file) << JoinLines(ScenarioDifferences(set, from_file));
  }
  Scenario set = base;
  SetScenarioNumber(set, "disturbances.w_R.noise.seed", 12345678901234.0);
  EXPECT_EQ(set.arm_disturbance.noise_options.seed, 12345678901234ull);
  SetScenarioNumber(set, "trajectory.segments[0].line.duration", 0.75);
  EXPECT_EQ(std::get<trajectories::Line>(set.trajectory.segments[0]).duration, 0.75);
  for (const char* key : {"disturbances.w_R.noise.enabled", "controller.use_reference_jerk", "controller.clip_voltage",
                          "controller.pid.back_emf_feedforward", "output.figures"}) {
    SCOPED_TRACE(key);
    const bool old_value = ParseScenarioYaml(FileSetting(base, key, "true"), "f.yaml", base) == base;
    Scenario flag = base;
    SetScenarioFlag(flag, key, !old_value);
    const Scenario from_file = ParseScenarioYaml(FileSetting(base, key, old_value ? "false" : "true"), "f.yaml", base);
    EXPECT_TRUE(flag == from_file) << JoinLines(ScenarioDifferences(flag, from_file));
    EXPECT_FALSE(flag == base);
  }
}

TEST(ScenarioYamlTest, TypedSetterErrorsNameTheKey) {
  Scenario s = PaperScenario();
  EXPECT_THAT([&] { SetScenarioNumber(s, "controller.lamda", 3); },
              ThrowsMessage<std::invalid_argument>(MatchesRegex(
                  R"(controller\.lamda: unknown key \(numeric keys: .*motors\.R\[0\.\.5\], .*controller\.lambda, .*)")));
  EXPECT_THAT([&] { SetScenarioNumber(s, "motors.R[6]", 3); },
              ThrowsMessage<std::invalid_argument>(MatchesRegex(R"(motors\.R\[6\]: unknown key .*)")));
  EXPECT_THAT([&] { SetScenarioNumber(s, "name", 3); },
              ThrowsMessage<std::invalid_argument>(MatchesRegex(R"(name: unknown key .*)")));
  EXPECT_THAT([&] { SetScenarioNumber(s, "controller.phi", -2); },
              ThrowsMessage<std::invalid_argument>(MatchesRegex(R"(controller\.phi: must be positive, got -2)")));
  EXPECT_THAT([&] { SetScenarioNumber(s, "motors.L[4]", 0); },
              ThrowsMessage<std::invalid_argument>(MatchesRegex(R"(motors\.L\[4\]: must be positive, got 0)")));
  EXPECT_THAT([&] { SetScenarioNumber(s, "ik.solution", 9); },
              ThrowsMessage<std::invalid_argument>(MatchesRegex(R"(ik\.solution: must be in 1\.\.8, got 9)")));
  EXPECT_THAT([&] { SetScenarioNumber(s, "ik.solution", 2.5); },
              ThrowsMessage<std::invalid_argument>(MatchesRegex(R"(ik\.solution: must be an integer, got 2\.5)")));
  EXPECT_THAT([&] { SetScenarioNumber(s, "disturbances.w_A.noise.seed", -1); },
              ThrowsMessage<std::invalid_argument>(MatchesRegex(R"(disturbances\.w_A\.noise\.seed: must be an integer, got -1)")));
  EXPECT_THAT([&] { SetScenarioFlag(s, "controller.phi", true); },
              ThrowsMessage<std::invalid_argument>(MatchesRegex(
                  R"(controller\.phi: unknown key \(true/false keys: .*controller\.clip_voltage.*)")));
  EXPECT_TRUE(s == PaperScenario());  // a refused value changes nothing
  EXPECT_THAT([] { GetScenarioNumber(PaperScenario(), "initial.q[0]"); },  // q(0) from IK: no numbers
              ThrowsMessage<std::invalid_argument>(MatchesRegex(R"(initial\.q\[0\]: unknown key .*)")));
}

TEST(ScenarioYamlTest, AFileThatOnlyShortensTheRunMovesTheSteadyWindowAsDurationDoes) {
  // The paper's steady window starts at 3 s; `duration_s: 2` alone must still run.
  const Scenario s = ParseScenarioYaml("name: short\nduration_s: 2\n", "short.yaml");
  EXPECT_EQ(s.duration_s, 2.0);
  EXPECT_EQ(s.steady_from_s, 1.0);
  Scenario option = PaperScenario();
  option.name = "short";
  SetScenarioDuration(option, 2.0);  // what `rled simulate --duration 2` does
  EXPECT_TRUE(s == option) << JoinLines(ScenarioDifferences(s, option));
  // A window that still fits is kept; one the file gives is the file's.
  EXPECT_EQ(ParseScenarioYaml("duration_s: 4\n", "long.yaml").steady_from_s, 3.0);
  EXPECT_EQ(ParseScenarioYaml("duration_s: 2\nsteady_from_s: 0.2\n", "both.yaml").steady_from_s, 0.2);
  EXPECT_THAT([] { ParseScenarioYaml("steady_from_s: 9\n", "steady.yaml"); },
              ThrowsMessage<std::invalid_argument>(
                  MatchesRegex("steady.yaml: scenario: steady_from_s: must be below duration_s = 8, got 9")));
}

TEST(ScenarioYamlTest, StringsRoundTripThroughTheWriter) {
  // The emitter quotes and escapes what YAML would otherwise read differently.
  for (const std::string& text : {std::string("a: b # c"), std::string("line\nbreak"), std::string("back\\slash \"q\""),
                                  std::string(" padded "), std::string("null"), std::string("true"), std::string("~"),
                                  std::string("[1, 2]"), std::string("0.5"), std::string(""), std::string("- item"),
                                  std::string("tab\there")}) {
    SCOPED_TRACE(text);
    Scenario s = PaperScenario();
    s.name = text;
    s.output.directory = text;
    const Scenario back = ParseScenarioYaml(ScenarioToYaml(s), "strings.yaml", Scenario{}, {.require_every_key = true});
    EXPECT_EQ(back.name, text);
    EXPECT_EQ(back.output.directory, text);
  }
}

TEST(ScenarioYamlTest, BadYamlAndMissingFile) {
  EXPECT_THAT([] { ParseScenarioYaml("controller: [1, 2\n", "broken.yaml"); },
              ThrowsMessage<std::invalid_argument>(MatchesRegex("broken.yaml:[0-9]+: not valid YAML: .*")));
  EXPECT_THAT([] { LoadScenarioFile("/nonexistent/x.yaml"); },
              ThrowsMessage<std::invalid_argument>(MatchesRegex("cannot read the scenario file '/nonexistent/x.yaml'")));
}

TEST(ScenarioYamlTest, MotorsHaveRotorInertiaGearRatioAndCurrentLimit) {
  const Scenario paper = PaperScenario();
  EXPECT_EQ(paper.motors.J_m, (actuators::MotorVector(6) << 1.7, 1.7, 0.2, 0.2, 0.2, 0.2).finished());
  EXPECT_EQ(paper.motors.N, actuators::MotorVector::Ones(6));
  EXPECT_TRUE((paper.motors.I_max.array() == std::numeric_limits<double>::infinity()).all());
  const Scenario s = ParseScenarioYaml(
      "motors:\n  J_m: [1, 2, 3, 4, 5, 6]\n  N: [100, -50, 1, 1, 1, 1]\n  I_max: [10, .inf, 3, 3, 3, 3]\n", "m.yaml");
  EXPECT_EQ(s.motors.N[1], -50.0);  // a motor turning against its joint
  EXPECT_EQ(s.motors.I_max[0], 10.0);
  EXPECT_TRUE(std::isinf(s.motors.I_max[1]));
  EXPECT_EQ(s.motors.J_m[5], 6.0);
  EXPECT_EQ(s.motors.R, paper.motors.R);  // left out: the base's
  EXPECT_TRUE(ParseScenarioYaml(ScenarioToYaml(s), "round.yaml") == s);
  EXPECT_THAT([] { ParseScenarioYaml("motors:\n  N: [1, 1, 0, 1, 1, 1]\n", "n.yaml"); },
              ThrowsMessage<std::invalid_argument>(
                  MatchesRegex("n.yaml:2: motors.N\\[2\\]: must be finite and non-zero, got 0")));
  EXPECT_THAT([] { ParseScenarioYaml("motors:\n  I_max: [1, 1, -2, 1, 1, 1]\n", "i.yaml"); },
              ThrowsMessage<std::invalid_argument>(
                  MatchesRegex("i.yaml:2: motors.I_max\\[2\\]: must be positive \\(.inf: no limit\\), got -2")));
  EXPECT_THAT([] { ParseScenarioYaml("motors:\n  J_m: [1, 1, -.inf, 1, 1, 1]\n", "j.yaml"); },
              ThrowsMessage<std::invalid_argument>(MatchesRegex("j.yaml:2: motors.J_m\\[2\\]: must be >= 0, got -.inf")));
}

TEST(ScenarioYamlTest, RobotAndMotorFilesAreReadBesideTheScenarioAndTheirErrorsHaveItsLine) {
  // Relative paths are taken from the scenario's directory, as the shipped scenarios give them.
  ScenarioYamlOptions beside;
  beside.directory = std::string(RLED_SOURCE_DIR) + "/diagrams/scenarios";
  const Scenario puma = ParseScenarioYaml(
      "robot: {file: ../robots/puma560.urdf, base: base_link, tip: tool}\n"
      "motors: {file: ../robots/puma560_motors.yaml}\n",
      "p.yaml", PaperScenario(), beside);
  EXPECT_EQ(puma.robot.file, std::string(RLED_SOURCE_DIR) + "/diagrams/robots/puma560.urdf");
  ASSERT_EQ(puma.motors.N.size(), 6);
  EXPECT_EQ(puma.motors.N[1], 107.815);  // the file's value, not the paper's 1
  EXPECT_EQ(puma.motors.J_m[0], 2e-4);

  EXPECT_THAT([] { ParseScenarioYaml("name: x\nrobot:\n  file: /nowhere/arm.urdf\n  base: b\n  tip: t\n", "r.yaml"); },
              ThrowsMessage<std::invalid_argument>(MatchesRegex("r.yaml:3: robot.file '/nowhere/arm.urdf': .+")));
  EXPECT_THAT([&] {
    ParseScenarioYaml("robot: {file: ../robots/puma560.urdf, base: base_link, tip: nothing}\n", "r.yaml",
                      PaperScenario(), beside);
  }, ThrowsMessage<std::invalid_argument>(MatchesRegex("r.yaml:1: robot.file '.*puma560.urdf': .*nothing.*")));
  EXPECT_THAT([] { ParseScenarioYaml("robot:\n  file: arm.urdf\n", "r.yaml"); },
              ThrowsMessage<std::invalid_argument>(MatchesRegex("r.yaml:.*: robot.base: missing.*")));
  EXPECT_THAT([] { ParseScenarioYaml("robot:\n  model: paper\n  file: arm.urdf\n", "r.yaml"); },
              ThrowsMessage<std::invalid_argument>(MatchesRegex("r.yaml:3: robot.file: give robot.model or robot.file, not both")));
  EXPECT_THAT([] { ParseScenarioYaml("robot:\n  model: paper\n  tip: t\n", "r.yaml"); },
              ThrowsMessage<std::invalid_argument>(MatchesRegex("r.yaml:3: robot.tip: only with robot.file")));
  // The paper's arm has 6 joints; the UR5's motors file names other joints.
  EXPECT_THAT([&] { ParseScenarioYaml("motors:\n  file: ../robots/ur5_motors.yaml\n", "m.yaml", PaperScenario(), beside); },
              ThrowsMessage<std::invalid_argument>(MatchesRegex("m.yaml:2: motors.file '.*ur5_motors.yaml': .*")));
  EXPECT_THAT([] { ParseScenarioYaml("motors:\n  file: m.yaml\n  R: [1, 1, 1, 1, 1, 1]\n", "m.yaml"); },
              ThrowsMessage<std::invalid_argument>(MatchesRegex("m.yaml:3: motors.R: not with motors.file")));
}

TEST(ScenarioYamlTest, JointPathsAreReadWithDurationsOrTimes) {
  const Scenario s = ParseScenarioYaml(
      "trajectory:\n  kind: joint\n  via: [[0, 0, 0, 0, 0, 0], [0.5, 0, 0, 0, 0, -1], [1, 1, 1, 1, 1, 1]]\n"
      "  durations: [1.5, 2]\n",
      "j.yaml");
  ASSERT_EQ(s.trajectory.via.size(), 3u);
  EXPECT_EQ(s.trajectory.via[1][5], -1.0);
  EXPECT_EQ(s.trajectory.durations, (std::vector<double>{1.5, 2.0}));
  EXPECT_TRUE(ParseScenarioYaml(ScenarioToYaml(s), "round.yaml") == s);
  const Scenario t = ParseScenarioYaml(
      "trajectory:\n  kind: joint\n  via: [[0, 0, 0, 0, 0, 0], [0.5, 0, 0, 0, 0, -1], [1, 1, 1, 1, 1, 1]]\n"
      "  times: [0.5, 2, 4]\n",
      "t.yaml");
  EXPECT_EQ(t.trajectory.start_time, 0.5);
  EXPECT_EQ(t.trajectory.durations, (std::vector<double>{1.5, 2.0}));
  EXPECT_THAT([] { ParseScenarioYaml("trajectory:\n  kind: joint\n  via: [[0, 0, 0, 0, 0, 0], [1, 2]]\n"
                                     "  durations: [1]\n", "v.yaml"); },
              ThrowsMessage<std::invalid_argument>(MatchesRegex(
                  "v.yaml:3: trajectory.via\\[1\\]: must have 6 entries \\(one per joint of the robot\\), got 2")));
  EXPECT_THAT([] { ParseScenarioYaml("trajectory:\n  kind: joint\n  via: [[0, 0, 0, 0, 0, 0], [1, 1, 1, 1, 1, 1]]\n"
                                     "  times: [1, 1]\n", "t.yaml"); },
              ThrowsMessage<std::invalid_argument>(MatchesRegex(
                  "t.yaml:4: trajectory.times\\[1\\]: must be later than the time before it, 1, got 1")));
  EXPECT_THAT([] { ParseScenarioYaml("trajectory:\n  kind: joint\n  via: [[0, 0, 0, 0, 0, 0], [1, 1, 1, 1, 1, 1]]\n"
                                     "  durations: [1, 2]\n", "d.yaml"); },
              ThrowsMessage<std::invalid_argument>(MatchesRegex(
                  "d.yaml: scenario: trajectory.durations: must have one entry per segment \\(1 for 2 via points\\), got 2")));
}

// A base scenario whose robot has 3 joints (made in code): a file gives 3 entries per joint,
// and the base's constant lists were fitted to 3 joints.
TEST(ScenarioYamlTest, PerJointListsHaveTheRobotsNumberOfJoints) {
  const Scenario base = testing::NJointScenario(3);
  EXPECT_EQ(base.plant.motor_R_scale, Eigen::VectorXd::Ones(3));  // fitted from the paper's six ones
  EXPECT_EQ(base.pid.kp, Eigen::VectorXd::Constant(3, 200.0));
  const Scenario s = ParseScenarioYaml("controller:\n  pid:\n    kp: [1, 2, 3]\n", "three.yaml", base);
  EXPECT_EQ(s.pid.kp, (Eigen::VectorXd(3) << 1, 2, 3).finished());
  EXPECT_THAT([&] { ParseScenarioYaml("controller:\n  pid:\n    kp: [1, 2, 3, 4, 5, 6]\n", "six.yaml", base); },
              ThrowsMessage<std::invalid_argument>(MatchesRegex(
                  "six.yaml:3: controller.pid.kp: must have 3 entries \\(one per joint of the robot\\), got 6")));
  // A file that makes the paper's 6-joint base a 6-joint robot of another kind keeps its lists.
  Scenario paper_chain = PaperScenario();
  FitScenarioToJoints(paper_chain, 3);  // the paper's motors differ per joint: left for the check
  EXPECT_EQ(paper_chain.motors.R.size(), 6);
  EXPECT_EQ(paper_chain.motors.N.size(), 3);  // all ones
}

}  // namespace
}  // namespace rled::diagrams

namespace rled::diagrams {
namespace {

// ik.lock: a list of joint names (each at its initial.q value) or a mapping name → value.
TEST(ScenarioYamlLockTest, ReadsBothFormsAndWritesThemBack) {
  ScenarioYamlOptions beside;
  beside.directory = std::string(RLED_SOURCE_DIR) + "/diagrams/scenarios";
  const std::string robot = "robot: {file: ../robots/panda.urdf, base: panda_link0, tip: panda_link8}\n"
                            "motors: {file: ../robots/panda_motors.yaml}\n";
  const Scenario listed = ParseScenarioYaml(robot + "ik:\n  lock: [panda_joint3]\n", "l.yaml", PaperScenario(), beside);
  ASSERT_EQ(listed.ik_lock.size(), 1u);
  EXPECT_EQ(listed.ik_lock[0].joint, "panda_joint3");
  EXPECT_FALSE(listed.ik_lock[0].value.has_value());
  const Scenario valued =
      ParseScenarioYaml(robot + "ik:\n  lock: {panda_joint7: 0.5}\n", "v.yaml", PaperScenario(), beside);
  ASSERT_EQ(valued.ik_lock.size(), 1u);
  EXPECT_EQ(valued.ik_lock[0].joint, "panda_joint7");
  EXPECT_EQ(valued.ik_lock[0].value, 0.5);
  for (const Scenario& s : {listed, valued}) {
    const Scenario back = ParseScenarioYaml(ScenarioToYaml(s), "saved.yaml", PaperScenario());
    EXPECT_TRUE(back == s) << JoinLines(ScenarioDifferences(back, s)) << ScenarioToYaml(s);
  }
  EXPECT_FALSE(listed == valued);
}

TEST(ScenarioYamlLockTest, ErrorsNameTheFileLineKeyAndJoint) {
  ScenarioYamlOptions beside;
  beside.directory = std::string(RLED_SOURCE_DIR) + "/diagrams/scenarios";
  const std::string robot = "robot: {file: ../robots/panda.urdf, base: panda_link0, tip: panda_link8}\n"
                            "motors: {file: ../robots/panda_motors.yaml}\nik:\n";
  auto parse = [&](const std::string& lock) { ParseScenarioYaml(robot + lock, "k.yaml", PaperScenario(), beside); };
  EXPECT_THAT([&] { parse("  lock: [panda_joint9]\n"); },
              ThrowsMessage<std::invalid_argument>(MatchesRegex(
                  "k.yaml:4: ik.lock: unknown joint 'panda_joint9' \\(robot '.*' has panda_joint1, .*, panda_joint7\\)")));
  EXPECT_THAT([&] { parse("  lock:\n    - panda_joint3\n    - panda_joint5\n"); },
              ThrowsMessage<std::invalid_argument>(MatchesRegex(
                  "k.yaml:5: ik.lock: robot '.*' has 7 joints: lock n - 6 = 1 of them, got 2")));
  EXPECT_THAT([&] { parse("  lock: {panda_joint4: 0.0}\n"); },
              ThrowsMessage<std::invalid_argument>(MatchesRegex(
                  "k.yaml:4: ik.lock.panda_joint4: the value 0 is outside the joint's limits \\[-3.0718, -0.0698\\]")));
  EXPECT_THAT([&] { parse("  lock: {panda_joint2: wide}\n"); },
              ThrowsMessage<std::invalid_argument>(MatchesRegex("k.yaml:4: ik.lock.panda_joint2: must be a number, got 'wide'")));
  EXPECT_THAT([&] { parse("  lock: panda_joint2\n"); },
              ThrowsMessage<std::invalid_argument>(MatchesRegex("k.yaml:4: ik.lock: must be a list of joint names or a "
                                                                "mapping from joint name to value.*")));
  // A 6-joint arm has nothing to lock.
  EXPECT_THAT([] { ParseScenarioYaml("ik:\n  lock: [joint1]\n", "six.yaml"); },
              ThrowsMessage<std::invalid_argument>(MatchesRegex(
                  "six.yaml:2: ik.lock: robot '.*' has 6 joints: only an arm of more than 6 locks joints")));
}

}  // namespace
}  // namespace rled::diagrams
