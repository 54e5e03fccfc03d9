#include "rled/diagrams/scenario_yaml.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <set>
#include <sstream>
#include <stdexcept>
#include <type_traits>
#include <variant>

#include "rled/diagrams/robot.h"
#include "rled/framework/number_format.h"

namespace rled::diagrams {
namespace {

using controllers::ControllerModel;
using controllers::SlidingModeLaw;

// ---------------------------------------------------------------------------------------
// Value checks shared by the loader and ValidateScenario.

struct Check {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool lo_open = false;
  bool hi_open = false;
  const char* text = "must be finite";
  int size = 0;  // vectors: required number of entries (0: any, at least one; kPerJoint: the robot's n)
  bool allow_infinity = false;  // +inf passes (a limit that is not given)
  bool nonzero = false;
};
// The size of a per-joint list: the robot's number of joints.
constexpr int kPerJoint = -1;
Check Finite() { return {}; }
Check Positive() { return {0.0, std::numeric_limits<double>::infinity(), true, false, "must be positive"}; }
Check NonNegative() { return {0.0, std::numeric_limits<double>::infinity(), false, false, "must be >= 0"}; }
Check Between(double lo, double hi, const char* text) { return {lo, hi, false, false, text}; }
Check Sized(Check check, int size) {
  check.size = size;
  return check;
}
Check PerJoint(Check check) { return Sized(check, kPerJoint); }
// A gear ratio: finite and non-zero (negative: the motor turns against the joint).
Check NonZero() {
  Check check;
  check.nonzero = true;
  check.text = "must be finite and non-zero";
  return check;
}
// A limit: positive, +inf (.inf in a file) for none.
Check PositiveOrInfinite() {
  Check check = Positive();
  check.allow_infinity = true;
  check.text = "must be positive (.inf: no limit)";
  return check;
}

// A number as YAML spells it (".nan", ".inf": a plain "nan" would read back as a string).
std::string YamlNumber(double x) {
  if (std::isnan(x)) return ".nan";
  if (std::isinf(x)) return x > 0 ? ".inf" : "-.inf";
  return FormatNumber(x);
}

// "" when x passes, else what is wrong ("must be positive, got -1").
std::string CheckNumber(double x, const Check& check) {
  if (check.allow_infinity && x == std::numeric_limits<double>::infinity()) return "";
  const bool ok = std::isfinite(x) && (check.lo_open ? x > check.lo : x >= check.lo) &&
                  (check.hi_open ? x < check.hi : x <= check.hi) && !(check.nonzero && x == 0.0);
  return ok ? "" : std::string(check.text) + ", got " + YamlNumber(x);
}

template <class Enum>
using EnumNames = std::vector<std::pair<const char*, Enum>>;

const EnumNames<SlidingModeLaw>& LawNames() {
  static const EnumNames<SlidingModeLaw> names = {{"smc", SlidingModeLaw::kSmc},
                                                  {"asmc", SlidingModeLaw::kAsmc},
                                                  {"asmc-boundary-layer", SlidingModeLaw::kAsmcBoundaryLayer}};
  return names;
}
const EnumNames<ControllerModel>& ModelNames() {
  static const EnumNames<ControllerModel> names = {{"none", ControllerModel::kNone},
                                                   {"back-emf-consistent", ControllerModel::kBackEmfConsistent},
                                                   {"back-emf-literal", ControllerModel::kBackEmfLiteral},
                                                   {"full", ControllerModel::kFull}};
  return names;
}

const EnumNames<ControllerType>& ControllerTypeNames() {
  static const EnumNames<ControllerType> names = {{"asmc", ControllerType::kAsmc},
                                                  {"pid", ControllerType::kPid},
                                                  {"computed_torque", ControllerType::kComputedTorque}};
  return names;
}

std::string JoinNames(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

// ---------------------------------------------------------------------------------------
// One description of the file format: every visitor (loader, writer, validator) walks it.

template <class V>
void VisitDisturbance(V& v, DisturbanceSpec& d) {
  v.Value("amplitude", d.amplitude, PerJoint(Finite()));
  v.Value("frequency", d.frequency, Finite());
  v.Group("noise", [&] {
    v.Value("enabled", d.noise);
    v.Value("rms", d.noise_options.rms, PerJoint(NonNegative()));
    v.Value("f_min_hz", d.noise_options.f_min_hz, NonNegative());
    v.Value("f_max_hz", d.noise_options.f_max_hz, Positive());
    v.Value("num_components", d.noise_options.num_components, Between(1, 1e6, "must be in [1, 1e6]"));
    v.Value("seed", d.noise_options.seed);
  });
}

template <class V>
void VisitScenario(V& v, Scenario& s) {
  v.Value("name", s.name);
  v.Group("robot", [&] { v.Robot(s.robot); });
  // From here on, per-joint lists have the robot's n entries.
  v.Joints(s.robot);
  v.Group("motors", [&] { v.Motors(s); });
  v.Group("plant", [&] {
    v.Value("motor_R_scale", s.plant.motor_R_scale, PerJoint(Positive()));
    v.Value("motor_L_scale", s.plant.motor_L_scale, PerJoint(Positive()));
    v.Value("motor_K_t_scale", s.plant.motor_K_t_scale, PerJoint(Positive()));
    v.Value("link_mass_scale", s.plant.link_mass_scale, PerJoint(Positive()));
  });
  v.Group("disturbances", [&] {
    v.Group("w_R", [&] { VisitDisturbance(v, s.arm_disturbance); });
    v.Group("w_A", [&] { VisitDisturbance(v, s.motor_disturbance); });
  });
  v.Group("trajectory", [&] {
    v.Choice("kind", s.trajectory.kind, {"paper", "segments", "joint"});
    v.Value("start_time", s.trajectory.start_time, Finite());
    v.Segments("segments", s.trajectory.segments);
    v.JointPath(s.trajectory);
  });
  v.Group("ik", [&] {
    v.Value("solution", s.ik_solution, Between(1, 8, "must be in 1..8"));
    v.Value("unwrap_period_s", s.ik_unwrap_period_s, Positive());
    v.Lock("lock", s.ik_lock, s.robot);
  });
  v.Group("controller", [&] {
    controllers::SlidingModeControllerOptions& c = s.controller;
    v.Enum("type", s.controller_type, ControllerTypeNames());
    v.Enum("law", c.law, LawNames());
    v.Value("use_reference_jerk", c.use_reference_jerk);
    v.Value("lambda", c.lambda, Positive());
    v.Value("phi", c.phi, Positive());
    v.Value("gamma", c.gamma, NonNegative());
    v.Value("beta", c.beta, NonNegative());
    v.Value("beta_hat_initial", c.beta_hat_initial, NonNegative());
    v.Enum("model", c.model, ModelNames());
    v.Value("input_matrix_error_amplitude", c.input_matrix_error_amplitude,
            {-1.0, 1.0, true, true, "must be in (-1, 1) (B^3 must stay invertible)"});
    v.Value("input_matrix_error_frequency", c.input_matrix_error_frequency, NonNegative());
    v.Value("clip_voltage", c.clip_voltage);
    v.Value("sample_period", c.sample_period, NonNegative());
    v.Group("pid", [&] {
      v.Value("kp", s.pid.kp, PerJoint(NonNegative()));
      v.Value("ki", s.pid.ki, PerJoint(NonNegative()));
      v.Value("kd", s.pid.kd, PerJoint(NonNegative()));
      v.Value("back_emf_feedforward", s.pid.back_emf_feedforward);
    });
    v.Group("computed_torque", [&] {
      v.Value("kp", s.computed_torque.kp, NonNegative());
      v.Value("kd", s.computed_torque.kd, NonNegative());
      v.Value("current_gain", s.computed_torque.current_gain, NonNegative());
    });
  });
  v.Group("initial", [&] {
    v.OptionalVector("q", s.initial.q, "ik");
    v.Value("qdot", s.initial.qdot, PerJoint(Finite()));
    v.Value("current", s.initial.current, PerJoint(Finite()));
  });
  v.Group("integrator", [&] {
    v.Choice("name", s.integrator, IntegratorNames());
    v.Value("step_size", s.integrator_settings.step_size, Positive());
    v.Value("relative_tolerance", s.integrator_settings.relative_tolerance, Positive());
    v.Value("absolute_tolerance", s.integrator_settings.absolute_tolerance, Positive());
    v.Value("max_step", s.integrator_settings.max_step, NonNegative());
    v.Value("initial_step", s.integrator_settings.initial_step, NonNegative());
    v.Value("max_order", s.integrator_settings.max_order, Between(0, 12, "must be in 0..12 (0: the method's highest)"));
    v.Value("max_error_test_failures", s.integrator_settings.max_error_test_failures,
            Between(1, 1000, "must be in 1..1000"));
    v.Value("nonlinear_convergence_coefficient", s.integrator_settings.nonlinear_convergence_coefficient,
            Between(0, 1, "must be in [0, 1] (0: CVODE's 0.1)"));
  });
  v.Value("duration_s", s.duration_s, Positive());
  v.Value("log_period_s", s.log_period_s, NonNegative());
  v.Value("steady_from_s", s.steady_from_s, NonNegative());
  v.Value("max_joint_speed", s.max_joint_speed, Positive());
  v.Group("output", [&] {
    v.Value("directory", s.output.directory);
    v.Value("figures", s.output.figures);
  });
}

// Segment fields, for the three visitors.
template <class V>
void VisitLine(V& v, trajectories::Line& x) {
  v.Value("start_position", x.start_position, Finite());
  v.Value("end_position", x.end_position, Finite());
  v.Value("start_rotation", x.start_rotation, Finite());
  v.Value("end_rotation", x.end_rotation, Finite());
  v.Value("duration", x.duration, Positive());
}
template <class V>
void VisitArc(V& v, trajectories::CircularArc& x) {
  v.Value("centre", x.centre, Finite());
  v.Value("axis", x.axis, Finite());
  v.Value("start_position", x.start_position, Finite());
  v.Value("angle", x.angle, Finite());
  v.Value("start_rotation", x.start_rotation, Finite());
  v.Value("end_rotation", x.end_rotation, Finite());
  v.Value("duration", x.duration, Positive());
}
template <class V>
void VisitHold(V& v, trajectories::Hold& x) {
  v.Value("position", x.position, Finite());
  v.Value("rotation", x.rotation, Finite());
  v.Value("duration", x.duration, Positive());
}
template <class V>
void VisitSegment(V& v, trajectories::Segment& segment) {
  if (auto* line = std::get_if<trajectories::Line>(&segment)) VisitLine(v, *line);
  if (auto* arc = std::get_if<trajectories::CircularArc>(&segment)) VisitArc(v, *arc);
  if (auto* hold = std::get_if<trajectories::Hold>(&segment)) VisitHold(v, *hold);
}
const char* SegmentKey(const trajectories::Segment& segment) {
  switch (segment.index()) {
    case 0: return "line";
    case 1: return "arc";
    default: return "hold";
  }
}

template <class T>
constexpr bool kIsEigen = std::is_base_of_v<Eigen::EigenBase<T>, T>;

// ---------------------------------------------------------------------------------------
// Loader.

class Loader {
 public:
  Loader(const YAML::Node& root, std::string file, bool strict, std::string directory)
      : file_(std::move(file)), directory_(std::move(directory)), strict_(strict) {
    stack_.push_back({root, "", {}});
  }

  void CheckRoot() const {
    if (!stack_.back().node.IsMap()) Throw(stack_.back().node, "", "a scenario file must be a mapping of keys");
  }
  void FinishRoot() { CheckUnknownKeys(); }
  void Ignore(const std::string& key) { seen().insert(key); }

  void Group(const char* key, const std::function<void()>& f) {
    YAML::Node child = Child(key);
    if (!child) return;
    if (!child.IsMap()) Throw(child, Path(key), "must be a mapping of keys, got " + Describe(child));
    stack_.push_back({child, Path(key), {}});
    f();
    CheckUnknownKeys();
    stack_.pop_back();
  }

  template <class T>
  void Value(const char* key, T& value, const Check& check = {}) {
    YAML::Node child = Child(key);
    if (!child) return;
    Read(child, Path(key), value, check);
  }

  void Choice(const char* key, std::string& value, const std::vector<std::string>& allowed) {
    YAML::Node child = Child(key);
    if (!child) return;
    std::string text;
    Read(child, Path(key), text, {});
    if (std::find(allowed.begin(), allowed.end(), text) == allowed.end()) {
      Throw(child, Path(key), "must be one of " + JoinNames(allowed) + ", got '" + text + "'");
    }
    value = text;
  }

  template <class E>
  void Enum(const char* key, E& value, const EnumNames<E>& names) {
    YAML::Node child = Child(key);
    if (!child) return;
    std::string text;
    Read(child, Path(key), text, {});
    std::vector<std::string> known;
    for (const auto& [name, e] : names) {
      if (text == name) {
        value = e;
        return;
      }
      known.push_back(name);
    }
    Throw(child, Path(key), "must be one of " + JoinNames(known) + ", got '" + text + "'");
  }

  void OptionalVector(const char* key, std::optional<Eigen::VectorXd>& value, const char* none) {
    YAML::Node child = Child(key);
    if (!child) return;
    if (child.IsScalar() && child.Scalar() == none) {
      value.reset();
      return;
    }
    Eigen::VectorXd q;
    Read(child, Path(key), q, PerJoint(Finite()));
    value = q;
  }

  void Robot(RobotSpec& robot) {
    const YAML::Node& node = stack_.back().node;
    const bool has_file = static_cast<bool>(node["file"]), has_model = static_cast<bool>(node["model"]);
    if (has_file && has_model) Throw(node["file"], Path("file"), "give robot.model or robot.file, not both");
    // A file names its chain's ends; a built-in model needs no more.
    const bool strict = strict_;
    if (has_file) {
      strict_ = true;
      Value("file", robot.file);
      robot.file = Resolve(robot.file);
      Value("base", robot.base);
      Value("tip", robot.tip);
      strict_ = strict;
      robot.model.clear();
      robot.chain.reset();
    } else {
      for (const char* key : {"base", "tip"}) {
        if (node[key]) Throw(node[key], Path(key), "only with robot.file");
      }
      Choice("model", robot.model, {"paper"});
      if (has_model) {
        robot.file.clear();
        robot.base.clear();
        robot.tip.clear();
        robot.chain.reset();
      }
    }
  }

  // A relative path names a file beside the scenario (ScenarioYamlOptions::directory).
  std::string Resolve(const std::string& path) const {
    if (path.empty() || directory_.empty() || std::filesystem::path(path).is_absolute()) return path;
    return (std::filesystem::path(directory_) / path).lexically_normal().string();
  }

  void Joints(const RobotSpec& robot) {
    try {
      joints_ = RobotJoints(robot);
    } catch (const std::invalid_argument& e) {
      const YAML::Node root = stack_.back().node;
      const YAML::Node at = root["robot"] ? (root["robot"]["file"] ? root["robot"]["file"] : root["robot"]) : root;
      Throw(at, "", e.what());
    }
  }
  int joints() const { return joints_; }

  void Motors(Scenario& s) {
    actuators::DcMotorParameters& m = s.motors;
    const YAML::Node& node = stack_.back().node;
    if (node["file"]) {
      // `motors: {file: y.yaml}`: the whole set from the file, nothing else here.
      for (auto it = node.begin(); it != node.end(); ++it) {
        if (it->first.Scalar() != "file") Throw(it->first, Path(it->first.Scalar()), "not with motors.file");
      }
      Value("file", s.motors_file);
      s.motors_file = Resolve(s.motors_file);
      try {
        m = LoadMotorsFile(s.motors_file, MakeRobot(s.robot));
      } catch (const std::invalid_argument& e) {
        Throw(node["file"], "", e.what());
      }
      return;
    }
    if (node.size() > 0) s.motors_file.clear();
    Value("R", m.R, PerJoint(Positive()));
    Value("L", m.L, PerJoint(Positive()));
    Value("K_t", m.K_t, PerJoint(Positive()));
    Value("V_max", m.V_max, PerJoint(Positive()));
    Value("J_m", m.J_m, PerJoint(NonNegative()));
    Value("N", m.N, PerJoint(NonZero()));
    Value("I_max", m.I_max, PerJoint(PositiveOrInfinite()));
    // K_v in V·s/rad, or as the datasheet gives it, in V/rpm (docs/model.md §2's table).
    const bool si = static_cast<bool>(node["K_v"]), rpm = static_cast<bool>(node["K_v_per_rpm"]);
    if (si && rpm) Throw(node["K_v_per_rpm"], Path("K_v_per_rpm"), "give K_v (V s/rad) or K_v_per_rpm, not both");
    seen().insert("K_v");
    seen().insert("K_v_per_rpm");
    if (rpm) {
      actuators::MotorVector per_rpm;
      Read(node["K_v_per_rpm"], Path("K_v_per_rpm"), per_rpm, PerJoint(Positive()));
      m.K_v = per_rpm.unaryExpr([](double kv) { return actuators::VoltsPerRpmToVoltSecondsPerRad(kv); });
    } else if (si) {
      Read(node["K_v"], Path("K_v"), m.K_v, PerJoint(Positive()));
    } else if (strict_) {
      Throw(node, Path("K_v"), "missing (give K_v in V s/rad or K_v_per_rpm)");
    }
  }

  // ik.lock: a list of joint names (each held at its initial.q entry) or a mapping from
  // joint name to value (a number, or `initial`); n − 6 joints of the robot's n.
  void Lock(const char* key, std::vector<LockedJointSpec>& lock, const RobotSpec& robot) {
    YAML::Node child = Child(key);
    if (!child) return;
    const std::string path = Path(key);
    std::vector<std::pair<YAML::Node, LockedJointSpec>> read;  // the name's node, for its line
    if (child.IsSequence()) {
      for (std::size_t i = 0; i < child.size(); ++i) {
        LockedJointSpec spec;
        Read(child[i], path + "[" + std::to_string(i) + "]", spec.joint, {});
        read.emplace_back(child[i], spec);
      }
    } else if (child.IsMap()) {
      for (auto it = child.begin(); it != child.end(); ++it) {
        LockedJointSpec spec;
        spec.joint = it->first.Scalar();
        const std::string value_path = path + "." + spec.joint;
        if (it->second.IsScalar() && it->second.Scalar() == "initial") {
          spec.value.reset();
        } else {
          spec.value = ReadNumber(it->second, value_path, Finite());
        }
        read.emplace_back(it->first, spec);
      }
    } else {
      Throw(child, path,
            "must be a list of joint names or a mapping from joint name to value (rad; initial: its initial.q), got " +
                Describe(child));
    }
    if (read.empty()) {
      lock.clear();
      return;
    }
    manipulator::Chain chain = [&] {
      try {
        return MakeRobot(robot);
      } catch (const std::invalid_argument& e) {
        Throw(child, path, e.what());
      }
    }();
    const int n = chain.num_joints();
    if (static_cast<int>(read.size()) != n - 6) {
      Throw(child, path,
            n <= 6 ? "robot '" + chain.name() + "' has " + std::to_string(n) +
                         " joints: only an arm of more than 6 locks joints"
                   : "robot '" + chain.name() + "' has " + std::to_string(n) + " joints: lock n - 6 = " +
                         std::to_string(n - 6) + " of them, got " + std::to_string(read.size()));
    }
    std::set<std::string> seen_names;
    for (const auto& [node, spec] : read) {
      int index = -1;
      std::vector<std::string> names;
      for (int i = 0; i < n; ++i) {
        names.push_back(chain.joint(i).name);
        if (chain.joint(i).name == spec.joint) index = i;
      }
      if (index < 0) {
        Throw(node, path, "unknown joint '" + spec.joint + "' (robot '" + chain.name() + "' has " + JoinNames(names) + ")");
      }
      if (!seen_names.insert(spec.joint).second) Throw(node, path, "joint '" + spec.joint + "' is given twice");
      const manipulator::Joint& joint = chain.joint(index);
      if (spec.value && (*spec.value < joint.lower_limit || *spec.value > joint.upper_limit)) {
        Throw(node, path + "." + spec.joint,
              "the value " + YamlNumber(*spec.value) + " is outside the joint's limits [" + YamlNumber(joint.lower_limit) +
                  ", " + YamlNumber(joint.upper_limit) + "]");
      }
    }
    lock.clear();
    for (const auto& entry : read) lock.push_back(entry.second);
  }

  void Segments(const char* key, std::vector<trajectories::Segment>& segments) {
    YAML::Node child = Child(key);
    if (!child) return;
    const std::string path = Path(key);
    if (!child.IsSequence()) Throw(child, path, "must be a list of segments, got " + Describe(child));
    std::vector<trajectories::Segment> out;
    for (std::size_t i = 0; i < child.size(); ++i) {
      const YAML::Node item = child[i];
      const std::string item_path = path + "[" + std::to_string(i) + "]";
      if (!item.IsMap() || item.size() != 1) {
        Throw(item, item_path, "must be a mapping with one key, line, arc or hold");
      }
      const std::string kind = item.begin()->first.Scalar();
      trajectories::Segment segment = trajectories::Hold{Eigen::Vector3d::Zero(), Eigen::Matrix3d::Identity(), 0.0};
      const Eigen::Vector3d zero = Eigen::Vector3d::Zero();
      const Eigen::Matrix3d identity = Eigen::Matrix3d::Identity();
      if (kind == "line") {
        segment = trajectories::Line{zero, zero, identity, identity, 0.0};
      } else if (kind == "arc") {
        segment = trajectories::CircularArc{zero, zero, zero, 0.0, identity, identity, 0.0};
      } else if (kind == "hold") {
        segment = trajectories::Hold{zero, identity, 0.0};
      } else {
        Throw(item.begin()->first, item_path + "." + kind, "unknown segment kind (known: line, arc, hold)");
      }
      const YAML::Node body = item.begin()->second;
      const std::string body_path = item_path + "." + kind;
      if (!body.IsMap()) Throw(body, body_path, "must be a mapping of keys, got " + Describe(body));
      // Every field of a segment is required: there is no base segment to take it from.
      const bool strict = strict_;
      strict_ = true;
      stack_.push_back({body, body_path, {}});
      VisitSegment(*this, segment);
      CheckUnknownKeys();
      stack_.pop_back();
      strict_ = strict;
      out.push_back(segment);
    }
    segments = std::move(out);
  }

  // trajectory.via (a list of points, n entries each) and trajectory.durations (one per
  // segment) or trajectory.times (one per via point: start_time is the first).
  void JointPath(TrajectorySpec& trajectory) {
    YAML::Node via = Child("via");
    if (via) {
      const std::string path = Path("via");
      if (!via.IsSequence()) Throw(via, path, "must be a list of via points (lists of joint angles), got " + Describe(via));
      std::vector<Eigen::VectorXd> points;
      for (std::size_t i = 0; i < via.size(); ++i) {
        Eigen::VectorXd q;
        Read(via[i], path + "[" + std::to_string(i) + "]", q, PerJoint(Finite()));
        points.push_back(q);
      }
      trajectory.via = std::move(points);
    }
    seen().insert("times");
    const YAML::Node& node = stack_.back().node;
    if (node["times"]) {
      if (node["durations"]) Throw(node["times"], Path("times"), "give trajectory.durations or trajectory.times, not both");
      if (node["start_time"]) Throw(node["times"], Path("times"), "give trajectory.start_time or trajectory.times, not both");
      const std::vector<double> times = ReadList(node["times"], Path("times"), Finite());
      if (times.empty()) Throw(node["times"], Path("times"), "must have one time per via point");
      trajectory.start_time = times.front();
      trajectory.durations.clear();
      for (std::size_t i = 1; i < times.size(); ++i) {
        if (!(times[i] > times[i - 1])) {
          Throw(node["times"][i], Path("times") + "[" + std::to_string(i) + "]",
                "must be later than the time before it, " + YamlNumber(times[i - 1]) + ", got " + YamlNumber(times[i]));
        }
        trajectory.durations.push_back(times[i] - times[i - 1]);
      }
      return;
    }
    YAML::Node durations = Child("durations");
    if (durations) trajectory.durations = ReadList(durations, Path("durations"), Positive());
  }

 private:
  // A list of numbers, possibly empty ([]).
  std::vector<double> ReadList(const YAML::Node& node, const std::string& path, const Check& check) const {
    if (!node.IsSequence()) Throw(node, path, "must be a list of numbers, got " + Describe(node));
    std::vector<double> out;
    for (std::size_t i = 0; i < node.size(); ++i) {
      out.push_back(ReadNumber(node[i], path + "[" + std::to_string(i) + "]", check));
    }
    return out;
  }

  struct Level {
    YAML::Node node;
    std::string path;
    std::set<std::string> seen;
  };

  std::set<std::string>& seen() { return stack_.back().seen; }

  std::string Path(const std::string& key) const {
    return stack_.back().path.empty() ? key : stack_.back().path + "." + key;
  }

  // The child `key` of the current mapping; a null node when absent (an error in strict
  // mode) and an error when present without a value.
  YAML::Node Child(const char* key) {
    seen().insert(key);
    const YAML::Node& node = stack_.back().node;
    YAML::Node child = node[key];
    if (!child) {
      if (strict_) Throw(node, Path(key), "missing (every key is required here)");
      return YAML::Node(YAML::NodeType::Undefined);
    }
    if (child.IsNull()) Throw(KeyNode(node, key), Path(key), "missing value");
    return child;
  }

  // The key node of `key` in `node` (for its line), or `node` itself.
  static YAML::Node KeyNode(const YAML::Node& node, const std::string& key) {
    for (auto it = node.begin(); it != node.end(); ++it) {
      if (it->first.Scalar() == key) return it->first;
    }
    return node;
  }

  void CheckUnknownKeys() {
    const Level& level = stack_.back();
    for (auto it = level.node.begin(); it != level.node.end(); ++it) {
      const std::string key = it->first.Scalar();
      if (level.seen.count(key) == 0) {
        std::vector<std::string> known(level.seen.begin(), level.seen.end());
        Throw(it->first, Path(key), "unknown key (known here: " + JoinNames(known) + ")");
      }
    }
  }

  static std::string Describe(const YAML::Node& node) {
    if (node.IsScalar()) return "'" + node.Scalar() + "'";
    if (node.IsSequence()) return "a list";
    if (node.IsMap()) return "a mapping";
    return "nothing";
  }

  [[noreturn]] void Throw(const YAML::Node& node, const std::string& path, const std::string& what) const {
    int line = node.Mark().line;
    if (line < 0) line = stack_.back().node.Mark().line;
    std::ostringstream message;
    message << file_ << ":" << (line + 1) << ": " << (path.empty() ? "" : path + ": ") << what;
    throw std::invalid_argument(message.str());
  }

  double ReadNumber(const YAML::Node& node, const std::string& path, const Check& check) const {
    if (!node.IsScalar()) Throw(node, path, "must be a number, got " + Describe(node));
    double x = 0.0;
    try {
      x = node.as<double>();
    } catch (const YAML::Exception&) {
      Throw(node, path, "must be a number, got " + Describe(node));
    }
    const std::string problem = CheckNumber(x, check);
    if (!problem.empty()) Throw(node, path, problem);
    return x;
  }

  template <class T>
  void Read(const YAML::Node& node, const std::string& path, T& value, const Check& check) const {
    if constexpr (std::is_same_v<T, std::string>) {
      if (!node.IsScalar()) Throw(node, path, "must be a string, got " + Describe(node));
      value = node.Scalar();
    } else if constexpr (std::is_same_v<T, bool>) {
      bool b = false;
      if (!node.IsScalar() || !YAML::convert<bool>::decode(node, b)) {
        Throw(node, path, "must be true or false, got " + Describe(node));
      }
      value = b;
    } else if constexpr (std::is_same_v<T, int> || std::is_same_v<T, std::uint64_t>) {
      if (!node.IsScalar()) Throw(node, path, "must be an integer, got " + Describe(node));
      T x{};
      try {
        x = node.as<T>();
      } catch (const YAML::Exception&) {
        Throw(node, path, "must be an integer, got " + Describe(node));
      }
      const std::string problem = CheckNumber(static_cast<double>(x), check);
      if (!problem.empty()) Throw(node, path, problem);
      value = x;
    } else if constexpr (std::is_same_v<T, double>) {
      value = ReadNumber(node, path, check);
    } else if constexpr (std::is_same_v<T, Eigen::Matrix3d>) {
      // Rows: [[r00, r01, r02], [r10, ...], [...]].
      if (!node.IsSequence() || node.size() != 3) Throw(node, path, "must be a 3 x 3 matrix given as 3 rows");
      for (int r = 0; r < 3; ++r) {
        const YAML::Node row = node[static_cast<std::size_t>(r)];
        if (!row.IsSequence() || row.size() != 3) Throw(row, path, "must be a 3 x 3 matrix given as 3 rows");
        for (int c = 0; c < 3; ++c) value(r, c) = ReadNumber(row[static_cast<std::size_t>(c)], path, check);
      }
    } else {
      static_assert(kIsEigen<T>, "unsupported scenario field type");
      constexpr int kFixed = T::RowsAtCompileTime;
      const int size = kFixed != Eigen::Dynamic ? kFixed : (check.size == kPerJoint ? joints_ : check.size);
      if (!node.IsSequence() || node.size() == 0) Throw(node, path, "must be a list of numbers, got " + Describe(node));
      if (size > 0 && static_cast<int>(node.size()) != size) {
        Throw(node, path,
              "must have " + std::to_string(size) + " entries" +
                  (check.size == kPerJoint ? " (one per joint of the robot)" : "") + ", got " +
                  std::to_string(node.size()));
      }
      if (static_cast<int>(node.size()) > T::MaxRowsAtCompileTime && T::MaxRowsAtCompileTime != Eigen::Dynamic) {
        Throw(node, path, "has too many entries");
      }
      T out(static_cast<Eigen::Index>(node.size()));
      for (std::size_t i = 0; i < node.size(); ++i) {
        const std::string element = path + "[" + std::to_string(i) + "]";
        out[static_cast<Eigen::Index>(i)] = ReadNumber(node[i], element, check);
      }
      value = out;
    }
  }

  std::string file_;
  std::string directory_;
  bool strict_;
  std::vector<Level> stack_;
  int joints_ = 6;
};

// ---------------------------------------------------------------------------------------
// Writers: the YAML text (yaml-cpp's emitter, which quotes and escapes what needs it) and
// the flat (path, text) list, from the same walk. Numbers are written as FormatNumber's
// text: yaml-cpp's own double output is not the shortest round-trip form.

template <class T>
std::string ValueText(const T& value) {
  if constexpr (std::is_same_v<T, std::string>) {
    return value;
  } else if constexpr (std::is_same_v<T, bool>) {
    return value ? "true" : "false";
  } else if constexpr (std::is_same_v<T, int> || std::is_same_v<T, std::uint64_t>) {
    return std::to_string(value);
  } else {
    return YamlNumber(value);
  }
}

class YamlWriter {
 public:
  explicit YamlWriter(const std::string& comment) { out_ << YAML::Comment(comment) << YAML::BeginMap; }
  std::string Finish() {
    out_ << YAML::EndMap;
    return std::string(out_.c_str()) + "\n";
  }

  void Group(const char* key, const std::function<void()>& f) {
    out_ << YAML::Key << key << YAML::Value << YAML::BeginMap;
    f();
    out_ << YAML::EndMap;
  }
  template <class T>
  void Value(const char* key, const T& value, const Check& = {}) {
    out_ << YAML::Key << key << YAML::Value;
    if constexpr (std::is_same_v<T, Eigen::Matrix3d>) {
      out_ << YAML::Flow << YAML::BeginSeq;
      for (int r = 0; r < 3; ++r) {
        out_ << YAML::BeginSeq;
        for (int c = 0; c < 3; ++c) out_ << YamlNumber(value(r, c));
        out_ << YAML::EndSeq;
      }
      out_ << YAML::EndSeq;
    } else if constexpr (kIsEigen<T>) {
      out_ << YAML::Flow << YAML::BeginSeq;
      for (Eigen::Index i = 0; i < value.size(); ++i) out_ << YamlNumber(value[i]);
      out_ << YAML::EndSeq;
    } else {
      out_ << ValueText(value);
    }
  }
  void Choice(const char* key, const std::string& value, const std::vector<std::string>&) { Value(key, value); }
  template <class E>
  void Enum(const char* key, const E& value, const EnumNames<E>& names) {
    for (const auto& [name, e] : names) {
      if (e == value) Value(key, std::string(name));
    }
  }
  void OptionalVector(const char* key, const std::optional<Eigen::VectorXd>& value, const char* none) {
    if (value) {
      Value(key, *value);
    } else {
      Value(key, std::string(none));
    }
  }
  void Robot(RobotSpec& robot) {
    if (robot.chain) {
      // A chain made in code has no file form: the text names it and does not read back.
      Value("model", "in code: " + robot.chain->name());
    } else if (!robot.file.empty()) {
      Value("file", robot.file);
      Value("base", robot.base);
      Value("tip", robot.tip);
    } else {
      Value("model", robot.model);
    }
  }
  void Joints(const RobotSpec&) {}
  void Motors(Scenario& s) {
    if (!s.motors_file.empty()) {
      Value("file", s.motors_file);
      return;
    }
    const actuators::DcMotorParameters& m = s.motors;
    Value("R", m.R);
    Value("L", m.L);
    Value("K_t", m.K_t);
    Value("V_max", m.V_max);
    Value("K_v", m.K_v);
    Value("J_m", m.J_m);
    Value("N", m.N);
    Value("I_max", m.I_max);
  }
  void JointPath(TrajectorySpec& trajectory) {
    out_ << YAML::Key << "via" << YAML::Value;
    if (trajectory.via.empty()) out_ << YAML::Flow;
    out_ << YAML::BeginSeq;
    for (const Eigen::VectorXd& q : trajectory.via) {
      out_ << YAML::Flow << YAML::BeginSeq;
      for (Eigen::Index i = 0; i < q.size(); ++i) out_ << YamlNumber(q[i]);
      out_ << YAML::EndSeq;
    }
    out_ << YAML::EndSeq;
    out_ << YAML::Key << "durations" << YAML::Value << YAML::Flow << YAML::BeginSeq;
    for (double d : trajectory.durations) out_ << YamlNumber(d);
    out_ << YAML::EndSeq;
  }
  void Lock(const char* key, const std::vector<LockedJointSpec>& lock, const RobotSpec&) {
    out_ << YAML::Key << key << YAML::Value << YAML::Flow << YAML::BeginMap;
    for (const LockedJointSpec& spec : lock) {
      out_ << YAML::Key << spec.joint << YAML::Value << (spec.value ? YamlNumber(*spec.value) : std::string("initial"));
    }
    out_ << YAML::EndMap;
  }
  void Segments(const char* key, std::vector<trajectories::Segment>& segments) {
    out_ << YAML::Key << key << YAML::Value;
    if (segments.empty()) out_ << YAML::Flow;
    out_ << YAML::BeginSeq;
    for (trajectories::Segment& segment : segments) {
      out_ << YAML::BeginMap << YAML::Key << SegmentKey(segment) << YAML::Value << YAML::BeginMap;
      VisitSegment(*this, segment);
      out_ << YAML::EndMap << YAML::EndMap;
    }
    out_ << YAML::EndSeq;
  }

 private:
  YAML::Emitter out_;
};

class Flattener {
 public:
  std::vector<std::pair<std::string, std::string>> flat;

  void Group(const char* key, const std::function<void()>& f) {
    path_.push_back(key);
    f();
    path_.pop_back();
  }
  template <class T>
  void Value(const char* key, const T& value, const Check& = {}) {
    if constexpr (std::is_same_v<T, Eigen::Matrix3d>) {
      std::string out = "[";
      for (int r = 0; r < 3; ++r) {
        out += (r ? ", [" : "[");
        for (int c = 0; c < 3; ++c) out += (c ? ", " : "") + YamlNumber(value(r, c));
        out += "]";
      }
      Add(key, out + "]");
    } else if constexpr (kIsEigen<T>) {
      std::string out = "[";
      for (Eigen::Index i = 0; i < value.size(); ++i) out += (i ? ", " : "") + YamlNumber(value[i]);
      Add(key, out + "]");
    } else {
      Add(key, ValueText(value));
    }
  }
  void Choice(const char* key, const std::string& value, const std::vector<std::string>&) { Add(key, value); }
  template <class E>
  void Enum(const char* key, const E& value, const EnumNames<E>& names) {
    for (const auto& [name, e] : names) {
      if (e == value) Add(key, name);
    }
  }
  void OptionalVector(const char* key, const std::optional<Eigen::VectorXd>& value, const char* none) {
    if (value) {
      Value(key, *value);
    } else {
      Add(key, none);
    }
  }
  void Robot(RobotSpec& robot) {
    if (robot.chain) {
      // Compared by identity: two chains made in code are the same robot when they are one object.
      std::ostringstream address;
      address << robot.chain.get();
      Add("chain", robot.chain->name() + " (" + std::to_string(robot.chain->num_joints()) + " joints, at " +
                       address.str() + ")");
    }
    Add("model", robot.model);
    Add("file", robot.file);
    Add("base", robot.base);
    Add("tip", robot.tip);
  }
  void Joints(const RobotSpec&) {}
  void Motors(Scenario& s) {
    // The values, whether from a file or not: a motors file read twice may have changed.
    Add("file", s.motors_file);
    const actuators::DcMotorParameters& m = s.motors;
    Value("R", m.R);
    Value("L", m.L);
    Value("K_t", m.K_t);
    Value("V_max", m.V_max);
    Value("K_v", m.K_v);
    Value("J_m", m.J_m);
    Value("N", m.N);
    Value("I_max", m.I_max);
  }
  void JointPath(TrajectorySpec& trajectory) {
    for (std::size_t i = 0; i < trajectory.via.size(); ++i) {
      Value(("via[" + std::to_string(i) + "]").c_str(), trajectory.via[i]);
    }
    if (trajectory.via.empty()) Add("via", "[]");
    std::string text = "[";
    for (std::size_t i = 0; i < trajectory.durations.size(); ++i) {
      text += (i ? ", " : "") + YamlNumber(trajectory.durations[i]);
    }
    Add("durations", text + "]");
  }
  void Lock(const char* key, const std::vector<LockedJointSpec>& lock, const RobotSpec&) {
    if (lock.empty()) Add(key, "{}");
    for (const LockedJointSpec& spec : lock) {
      Add(std::string(key) + "." + spec.joint, spec.value ? YamlNumber(*spec.value) : std::string("initial"));
    }
  }
  void Segments(const char* key, std::vector<trajectories::Segment>& segments) {
    if (segments.empty()) Add(key, "[]");
    for (std::size_t i = 0; i < segments.size(); ++i) {
      path_.push_back(std::string(key) + "[" + std::to_string(i) + "]");
      path_.push_back(SegmentKey(segments[i]));
      VisitSegment(*this, segments[i]);
      path_.pop_back();
      path_.pop_back();
    }
  }

 private:
  void Add(const std::string& key, const std::string& text) {
    std::string path;
    for (const std::string& p : path_) path += p + ".";
    flat.emplace_back(path + key, text);
  }
  std::vector<std::string> path_;
};

// ---------------------------------------------------------------------------------------
// Validator: the loader's checks on a scenario made in code.

class Validator {
 public:
  void Group(const char* key, const std::function<void()>& f) {
    path_.push_back(key);
    f();
    path_.pop_back();
  }
  template <class T>
  void Value(const char* key, const T& value, const Check& check = {}) {
    if constexpr (std::is_same_v<T, std::string> || std::is_same_v<T, bool>) {
      return;
    } else if constexpr (std::is_arithmetic_v<T>) {
      Report(key, CheckNumber(static_cast<double>(value), check));
    } else {
      if (check.size > 0 && value.size() != check.size) {
        Report(key, "must have " + std::to_string(check.size) + " entries, got " + std::to_string(value.size()));
      }
      if (check.size == kPerJoint && value.size() != joints_) {
        Report(key, "must have " + std::to_string(joints_) + " entries (one per joint of the robot), got " +
                        std::to_string(value.size()));
      }
      for (Eigen::Index i = 0; i < value.size(); ++i) Report(key, CheckNumber(value.data()[i], check));
    }
  }
  void Choice(const char* key, const std::string& value, const std::vector<std::string>& allowed) {
    if (std::find(allowed.begin(), allowed.end(), value) == allowed.end()) {
      Report(key, "must be one of " + JoinNames(allowed) + ", got '" + value + "'");
    }
  }
  template <class E>
  void Enum(const char*, const E&, const EnumNames<E>&) {}
  void OptionalVector(const char* key, const std::optional<Eigen::VectorXd>& value, const char*) {
    if (value) Value(key, *value, PerJoint(Finite()));
  }
  void Robot(RobotSpec& robot) {
    if (robot.chain || !robot.file.empty()) return;
    Choice("model", robot.model, {"paper"});
  }
  void Joints(const RobotSpec& robot) {
    try {
      joints_ = RobotJoints(robot);
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(std::string("scenario: ") + e.what());
    }
  }
  void Motors(Scenario& s) {
    const actuators::DcMotorParameters& m = s.motors;
    Value("R", m.R, PerJoint(Positive()));
    Value("L", m.L, PerJoint(Positive()));
    Value("K_t", m.K_t, PerJoint(Positive()));
    Value("V_max", m.V_max, PerJoint(Positive()));
    Value("K_v", m.K_v, PerJoint(Positive()));
    Value("J_m", m.J_m, PerJoint(NonNegative()));
    Value("N", m.N, PerJoint(NonZero()));
    Value("I_max", m.I_max, PerJoint(PositiveOrInfinite()));
  }
  void JointPath(TrajectorySpec& trajectory) {
    for (std::size_t i = 0; i < trajectory.via.size(); ++i) {
      Value(("via[" + std::to_string(i) + "]").c_str(), trajectory.via[i], PerJoint(Finite()));
    }
    for (std::size_t i = 0; i < trajectory.durations.size(); ++i) {
      Report(("durations[" + std::to_string(i) + "]").c_str(), CheckNumber(trajectory.durations[i], Positive()));
    }
  }
  int joints() const { return joints_; }
  // The names and the count against the chain: LockedJoints (ik_factory.h) when the diagram is built.
  void Lock(const char* key, const std::vector<LockedJointSpec>& lock, const RobotSpec&) {
    for (const LockedJointSpec& spec : lock) {
      if (spec.value) Report((std::string(key) + "." + spec.joint).c_str(), CheckNumber(*spec.value, Finite()));
    }
  }
  void Segments(const char*, std::vector<trajectories::Segment>&) {}  // OperationalTrajectory checks them

 private:
  void Report(const char* key, const std::string& problem) {
    if (problem.empty()) return;
    std::string path;
    for (const std::string& p : path_) path += p + ".";
    throw std::invalid_argument("scenario: " + path + key + ": " + problem);
  }
  std::vector<std::string> path_;
  int joints_ = 6;
};

// ---------------------------------------------------------------------------------------
// Fitter: per-joint lists of one value throughout, resized to the robot's n
// (FitScenarioToJoints).

class Fitter {
 public:
  explicit Fitter(int n) : n_(n) {}
  void Group(const char*, const std::function<void()>& f) { f(); }
  template <class T>
  void Value(const char*, T& value, const Check& check = {}) {
    if constexpr (kIsEigen<T>) {
      if constexpr (T::RowsAtCompileTime == Eigen::Dynamic) Fit(value, check);
    }
  }
  template <class T>
  void Fit(T& value, const Check& check) {
    {
      if (check.size != kPerJoint || value.size() == n_ || value.size() == 0) return;
      const double first = value[0];
      for (Eigen::Index i = 1; i < value.size(); ++i) {
        // Bitwise equal (NaN never is): only a true constant is broadcast.
        if (!(value[i] == first)) return;
      }
      value = T::Constant(n_, first);
    }
  }
  void Choice(const char*, const std::string&, const std::vector<std::string>&) {}
  template <class E>
  void Enum(const char*, const E&, const EnumNames<E>&) {}
  void OptionalVector(const char*, std::optional<Eigen::VectorXd>&, const char*) {}
  void Robot(RobotSpec&) {}
  void Joints(const RobotSpec&) {}
  void Motors(Scenario& s) {
    actuators::DcMotorParameters& m = s.motors;
    for (actuators::MotorVector* v : {&m.R, &m.L, &m.K_t, &m.V_max, &m.K_v, &m.J_m, &m.N, &m.I_max}) {
      Value("", *v, PerJoint(Finite()));
    }
  }
  void JointPath(TrajectorySpec&) {}
  void Lock(const char*, const std::vector<LockedJointSpec>&, const RobotSpec&) {}
  void Segments(const char*, std::vector<trajectories::Segment>&) {}

 private:
  int n_;
};

// ---------------------------------------------------------------------------------------
// Values by key path (a typed setter and getter for the tuner): the walk calls
// f(path, field) for every number and true/false key, a vector's entries as "path[i]";
// `field` points at the value and carries the loader's check of that key.

struct ScalarField {
  std::variant<double*, int*, std::uint64_t*, bool*> value;
  Check check;
  bool is_flag() const { return std::holds_alternative<bool*>(value); }
};

template <class F>
class ScalarWalker {
 public:
  explicit ScalarWalker(F& f) : f_(f) {}

  void Group(const char* key, const std::function<void()>& body) {
    path_.push_back(key);
    body();
    path_.pop_back();
  }
  template <class T>
  void Value(const char* key, T& value, const Check& check = {}) {
    if constexpr (std::is_same_v<T, double> || std::is_same_v<T, int> || std::is_same_v<T, std::uint64_t> ||
                  std::is_same_v<T, bool>) {
      f_(Path(key), ScalarField{&value, check});
    } else if constexpr (kIsEigen<T> && !std::is_same_v<T, Eigen::Matrix3d>) {
      const std::string path = Path(key);
      for (Eigen::Index i = 0; i < value.size(); ++i) {
        f_(path + "[" + std::to_string(i) + "]", ScalarField{&value[i], check});
      }
    }
  }
  void Choice(const char*, const std::string&, const std::vector<std::string>&) {}
  template <class E>
  void Enum(const char*, const E&, const EnumNames<E>&) {}
  void OptionalVector(const char* key, std::optional<Eigen::VectorXd>& value, const char*) {
    if (value) Value(key, *value, Finite());
  }
  void Robot(RobotSpec&) {}
  void Joints(const RobotSpec&) {}
  void Motors(Scenario& s) {
    actuators::DcMotorParameters& m = s.motors;
    Value("R", m.R, Positive());
    Value("L", m.L, Positive());
    Value("K_t", m.K_t, Positive());
    Value("V_max", m.V_max, Positive());
    Value("K_v", m.K_v, Positive());
    Value("J_m", m.J_m, NonNegative());
    Value("N", m.N, NonZero());
    Value("I_max", m.I_max, PositiveOrInfinite());
  }
  void JointPath(TrajectorySpec& trajectory) {
    for (std::size_t i = 0; i < trajectory.durations.size(); ++i) {
      f_(Path("durations[" + std::to_string(i) + "]"), ScalarField{&trajectory.durations[i], Positive()});
    }
  }
  void Lock(const char*, const std::vector<LockedJointSpec>&, const RobotSpec&) {}
  void Segments(const char* key, std::vector<trajectories::Segment>& segments) {
    for (std::size_t i = 0; i < segments.size(); ++i) {
      path_.push_back(std::string(key) + "[" + std::to_string(i) + "]");
      path_.push_back(SegmentKey(segments[i]));
      VisitSegment(*this, segments[i]);
      path_.pop_back();
      path_.pop_back();
    }
  }

 private:
  std::string Path(const std::string& key) const {
    std::string path;
    for (const std::string& p : path_) path += p + ".";
    return path + key;
  }
  F& f_;
  std::vector<std::string> path_;
};

template <class F>
void WalkScalars(Scenario& scenario, F f) {
  ScalarWalker<F> walker(f);
  VisitScenario(walker, scenario);
}

// "a, b, motors.R[0..5], ...": the keys of one kind, a vector's entries as one range.
std::string KeysText(Scenario& scenario, bool flags) {
  std::vector<std::string> items;
  std::string last_vector;
  int last_index = -1;
  WalkScalars(scenario, [&](const std::string& key, const ScalarField& field) {
    if (field.is_flag() != flags) return;
    const std::size_t bracket = key.back() == ']' ? key.rfind('[') : std::string::npos;
    if (bracket == std::string::npos) {
      items.push_back(key);
      last_vector.clear();
      return;
    }
    const std::string vector = key.substr(0, bracket);
    const int index = std::stoi(key.substr(bracket + 1));
    if (vector == last_vector && index == last_index + 1) {
      items.back() = vector + "[0.." + std::to_string(index) + "]";
    } else {
      items.push_back(key);
    }
    last_vector = vector;
    last_index = index;
  });
  return JoinNames(items);
}

// The number (flags: the true/false key) at `key`, or "<key>: unknown key (numeric keys: ...)".
ScalarField FindScalar(Scenario& scenario, const std::string& key, bool flag) {
  std::optional<ScalarField> found;
  WalkScalars(scenario, [&](const std::string& path, const ScalarField& field) {
    if (path == key && field.is_flag() == flag) found = field;
  });
  if (!found) {
    throw std::invalid_argument(key + ": unknown key (" + (flag ? "true/false" : "numeric") +
                                " keys: " + KeysText(scenario, flag) + ")");
  }
  return *found;
}

}  // namespace

Scenario ParseScenarioYaml(const std::string& text, const std::string& file_name, const Scenario& base,
                           const ScenarioYamlOptions& options) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    throw std::invalid_argument(file_name + ":" + std::to_string(e.mark.line + 1) + ": not valid YAML: " + e.msg);
  }
  Scenario scenario = base;
  Loader loader(root, file_name, options.require_every_key, options.directory);
  loader.CheckRoot();
  for (const std::string& key : options.ignored_keys) loader.Ignore(key);
  VisitScenario(loader, scenario);
  loader.FinishRoot();
  // A file that changes the robot keeps the base's constant lists (plant factors, zero
  // initial velocities, ...) on the new number of joints; the others it must give.
  FitScenarioToJoints(scenario, loader.joints());
  // A file that only shortens the run moves the steady window as --duration does.
  const YAML::Node& keys = root;
  if (keys["duration_s"] && !keys["steady_from_s"]) SetScenarioDuration(scenario, scenario.duration_s);
  try {
    ValidateScenario(scenario);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(file_name + ": " + e.what());
  }
  return scenario;
}

Scenario LoadScenarioFile(const std::string& path, const Scenario& base, const ScenarioYamlOptions& options) {
  std::ifstream in(path);
  if (!in) throw std::invalid_argument("cannot read the scenario file '" + path + "'");
  std::stringstream buffer;
  buffer << in.rdbuf();
  ScenarioYamlOptions with_directory = options;
  if (with_directory.directory.empty()) {
    with_directory.directory = std::filesystem::absolute(path).parent_path().string();
  }
  return ParseScenarioYaml(buffer.str(), std::filesystem::path(path).filename().string(), base, with_directory);
}

std::string ScenarioToYaml(const Scenario& scenario) {
  Scenario copy = scenario;
  YamlWriter writer("rled scenario (docs/model.md §4 describes the paper's reference run)");
  VisitScenario(writer, copy);
  return writer.Finish();
}

void SaveScenarioFile(const Scenario& scenario, const std::string& path) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp);
    out << ScenarioToYaml(scenario);
    if (!out) throw std::runtime_error("cannot write '" + tmp + "'");
  }
  std::filesystem::rename(tmp, path);
}

std::vector<std::pair<std::string, std::string>> FlattenScenario(const Scenario& scenario) {
  Scenario copy = scenario;
  Flattener flattener;
  VisitScenario(flattener, copy);
  return flattener.flat;
}

std::vector<std::string> ScenarioNumberKeys(const Scenario& scenario) {
  Scenario copy = scenario;
  std::vector<std::string> keys;
  WalkScalars(copy, [&](const std::string& path, const ScalarField& field) {
    if (!field.is_flag()) keys.push_back(path);
  });
  return keys;
}

std::string ScenarioNumberKeysText(const Scenario& scenario) {
  Scenario copy = scenario;
  return KeysText(copy, false);
}

double GetScenarioNumber(const Scenario& scenario, const std::string& key) {
  Scenario copy = scenario;
  const ScalarField field = FindScalar(copy, key, false);
  return std::visit([](const auto* value) { return static_cast<double>(*value); }, field.value);
}

void SetScenarioNumber(Scenario& scenario, const std::string& key, double value) {
  const ScalarField field = FindScalar(scenario, key, false);
  std::string problem = CheckNumber(value, field.check);
  std::visit(
      [&](auto* target) {
        using T = std::remove_pointer_t<decltype(target)>;
        if constexpr (!std::is_same_v<T, double>) {
          // An integer key takes whole numbers its type holds (a seed, an IK solution).
          const bool whole = std::isfinite(value) && value == std::floor(value) &&
                             value >= static_cast<double>(std::numeric_limits<T>::min()) &&
                             value < static_cast<double>(std::numeric_limits<T>::max()) + 1.0;
          if (!whole) problem = "must be an integer, got " + YamlNumber(value);
        }
        if (!problem.empty()) throw std::invalid_argument(key + ": " + problem);
        *target = static_cast<T>(value);
      },
      field.value);
}

void SetScenarioFlag(Scenario& scenario, const std::string& key, bool value) {
  *std::get<bool*>(FindScalar(scenario, key, true).value) = value;
}

void FitScenarioToJoints(Scenario& scenario, int num_joints) {
  Fitter fitter(num_joints);
  VisitScenario(fitter, scenario);
}

void ValidateScenario(const Scenario& scenario) {
  Scenario copy = scenario;
  Validator validator;
  VisitScenario(validator, copy);
  if (scenario.trajectory.kind == "joint") {
    const std::size_t m = scenario.trajectory.via.size();
    if (m < 2) {
      throw std::invalid_argument("scenario: trajectory.via: kind 'joint' needs at least 2 via points, got " +
                                  std::to_string(m));
    }
    if (scenario.trajectory.durations.size() + 1 != m) {
      throw std::invalid_argument("scenario: trajectory.durations: must have one entry per segment (" +
                                  std::to_string(m - 1) + " for " + std::to_string(m) + " via points), got " +
                                  std::to_string(scenario.trajectory.durations.size()));
    }
  }
  if (!(scenario.steady_from_s < scenario.duration_s)) {
    throw std::invalid_argument("scenario: steady_from_s: must be below duration_s = " +
                                YamlNumber(scenario.duration_s) + ", got " + YamlNumber(scenario.steady_from_s));
  }
  for (const auto& [name, d] : {std::pair{"w_R", &scenario.arm_disturbance}, std::pair{"w_A", &scenario.motor_disturbance}}) {
    if (d->noise && !(d->noise_options.f_min_hz < d->noise_options.f_max_hz)) {
      throw std::invalid_argument(std::string("scenario: disturbances.") + name +
                                  ".noise.f_min_hz: must be below f_max_hz = " +
                                  YamlNumber(d->noise_options.f_max_hz) + ", got " +
                                  YamlNumber(d->noise_options.f_min_hz));
    }
  }
  if (scenario.integrator == "cvode-bdf" && scenario.integrator_settings.max_order > 5) {
    throw std::invalid_argument("scenario: integrator.max_order: must be in 0..5 for cvode-bdf (0: 5), got " +
                                std::to_string(scenario.integrator_settings.max_order));
  }
  if (scenario.trajectory.kind == "segments" && scenario.trajectory.segments.empty()) {
    throw std::invalid_argument("scenario: trajectory.segments: kind 'segments' needs at least one segment");
  }
}

}  // namespace rled::diagrams
