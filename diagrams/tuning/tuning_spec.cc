#include "rled/diagrams/tuning/tuning_spec.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <set>
#include <sstream>
#include <stdexcept>
#include <type_traits>

#include "rled/diagrams/scenario_yaml.h"
#include "rled/framework/number_format.h"

namespace rled::tuning {
namespace {

std::string Join(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

bool Contains(const std::vector<std::string>& names, const std::string& name) {
  return std::find(names.begin(), names.end(), name) != names.end();
}

// What is wrong with one parameter's bounds ("" when fine).
std::string BoundsProblem(const TunedParameter& p) {
  if (!std::isfinite(p.min) || !std::isfinite(p.max)) return "bounds must be finite";
  if (!(p.min < p.max)) {
    return "min must be below max (inverted or empty bounds), got min " + FormatNumber(p.min) + ", max " +
           FormatNumber(p.max);
  }
  if (p.log_scale && !(p.min > 0)) return "a log-scaled parameter needs min > 0, got min " + FormatNumber(p.min);
  return "";
}

// The range a number must lie in (upper bound included), and how to say it.
struct Range {
  double lo = -std::numeric_limits<double>::infinity();
  bool lo_open = false;
  double hi = std::numeric_limits<double>::infinity();
  const char* text = "must be finite";
};
constexpr double kInf = std::numeric_limits<double>::infinity();
Range AtLeast(double lo, const char* text) { return {lo, false, kInf, text}; }
Range Positive() { return {0.0, true, kInf, "must be positive"}; }

// "" when x is in the range, else what is wrong ("must be at least 2, got 1").
std::string RangeProblem(double x, const Range& range) {
  const bool ok = std::isfinite(x) && (range.lo_open ? x > range.lo : x >= range.lo) && x <= range.hi;
  return ok ? "" : std::string(range.text) + ", got " + FormatNumber(x);
}

const std::vector<std::pair<const char*, RobustAggregate>>& AggregateNames() {
  static const std::vector<std::pair<const char*, RobustAggregate>> names = {{"mean", RobustAggregate::kMean},
                                                                            {"worst", RobustAggregate::kWorst}};
  return names;
}

// ---------------------------------------------------------------------------------------
// One description of the `tuning:` section: the loader, the writer and the validator walk it.

template <class V>
void VisitTuningSpec(V& v, TuningSpec& spec) {
  v.Parameters("parameters", spec.parameters);
  v.Cost("cost", spec.cost);
  v.Group("constraints", [&] {
    v.Value("peak_voltage", spec.constraints.peak_voltage);
    v.Optional("reaching_time_max_s", spec.constraints.reaching_time_max_s, {0.0, true, kInf, "must be positive (or none)"});
    v.Optional("steady_e_inf_max_rad", spec.constraints.steady_e_inf_max_rad, {0.0, true, kInf, "must be positive (or none)"});
  });
  v.Group("robust", [&] {
    v.Enum("aggregate", spec.robust.aggregate, AggregateNames());
    v.Plants("plants", spec.robust.plants);
  });
  v.Group("algorithm", [&] {
    AlgorithmSpec& a = spec.algorithm;
    v.Choice("global", a.global, GlobalAlgorithmNames());
    v.Choice("local", a.local, LocalAlgorithmNames());
    v.Value("searches", a.searches, AtLeast(1, "must be at least 1"));
    v.Value("global_fraction", a.global_fraction, {0.0, true, 1.0, "must be in (0, 1]"});
    v.Value("local_initial_step", a.local_initial_step, {0.0, true, 1.0, "must be in (0, 1] (a share of the box width)"});
    v.Value("local_xtol", a.local_xtol, Positive());
  });
  v.Group("budget", [&] {
    v.Value("max_evaluations", spec.budget.max_evaluations, AtLeast(2, "must be at least 2"));
    v.Value("max_time_s", spec.budget.max_time_s, AtLeast(0, "must be >= 0 (0: unlimited)"));
  });
  v.Value("seed", spec.seed, AtLeast(0, "must be >= 0"));
  v.Value("penalty_weight", spec.penalty_weight, AtLeast(0, "must be >= 0"));
  v.Value("failure_cost", spec.failure_cost, Positive());
}

// ---------------------------------------------------------------------------------------
// Loader: file:line in every message.

class SpecLoader {
 public:
  SpecLoader(const YAML::Node& section, std::string file) : file_(std::move(file)) {
    if (!section.IsMap()) Throw(section, "tuning", "must be a mapping of keys");
    stack_.push_back({section, "tuning", {}});
  }
  void Finish() { CheckUnknownKeys(); }

  void Group(const char* key, const std::function<void()>& f) {
    const YAML::Node child = Child(key);
    if (!child) return;
    if (!child.IsMap()) Throw(child, Path(key), "must be a mapping of keys");
    stack_.push_back({child, Path(key), {}});
    f();
    CheckUnknownKeys();
    stack_.pop_back();
  }

  template <class T>
  void Value(const char* key, T& value, const Range& range = {}) {
    const YAML::Node child = Child(key);
    if (!child) return;
    if constexpr (std::is_same_v<T, bool>) {
      value = Bool(child, Path(key));
    } else if constexpr (std::is_same_v<T, double>) {
      value = Number(child, Path(key), range);
    } else {
      long long x = 0;
      if (!child.IsScalar() || !YAML::convert<long long>::decode(child, x)) Throw(child, Path(key), "must be an integer");
      const std::string problem = RangeProblem(static_cast<double>(x), range);
      if (!problem.empty()) Throw(child, Path(key), problem);
      if (static_cast<double>(x) > static_cast<double>(std::numeric_limits<T>::max())) {
        Throw(child, Path(key), "must be at most " + std::to_string(std::numeric_limits<T>::max()));
      }
      value = static_cast<T>(x);
    }
  }
  void Optional(const char* key, std::optional<double>& value, const Range& range) {
    const YAML::Node child = Child(key);
    if (!child) return;
    if (child.IsScalar() && (child.Scalar() == "none" || child.Scalar() == "off")) {
      value.reset();
    } else {
      value = Number(child, Path(key), range);
    }
  }
  void Choice(const char* key, std::string& value, const std::vector<std::string>& allowed) {
    const YAML::Node child = Child(key);
    if (!child) return;
    const std::string text = String(child, Path(key));
    if (!Contains(allowed, text)) Throw(child, Path(key), "must be one of " + Join(allowed) + ", got '" + text + "'");
    value = text;
  }
  template <class E>
  void Enum(const char* key, E& value, const std::vector<std::pair<const char*, E>>& names) {
    const YAML::Node child = Child(key);
    if (!child) return;
    const std::string text = String(child, Path(key));
    std::vector<std::string> known;
    for (const auto& [name, e] : names) {
      if (text == name) {
        value = e;
        return;
      }
      known.push_back(name);
    }
    Throw(child, Path(key), "must be one of " + Join(known) + ", got '" + text + "'");
  }

  void Parameters(const char* key, std::vector<TunedParameter>& parameters) {
    const YAML::Node node = Child(key);
    if (!node) return;
    const std::string path = Path(key);
    if (!node.IsMap() || node.size() == 0) Throw(node, path, "must be a mapping of scenario keys to {min, max, log}");
    parameters.clear();
    for (auto it = node.begin(); it != node.end(); ++it) {
      TunedParameter p;
      p.key = it->first.Scalar();
      const std::string item = path + "." + p.key;
      const YAML::Node body = it->second;
      Keys(body, item, {"min", "max", "log"});
      for (const char* bound : {"min", "max"}) {
        if (!body[bound]) Throw(body, item + "." + bound, "missing");
      }
      p.min = Number(body["min"], item + ".min", {});
      p.max = Number(body["max"], item + ".max", {});
      if (body["log"]) p.log_scale = Bool(body["log"], item + ".log");
      const std::string problem = BoundsProblem(p);
      if (!problem.empty()) Throw(it->first, item, problem);
      for (const TunedParameter& q : parameters) {
        if (q.key == p.key) Throw(it->first, item, "given twice");
      }
      parameters.push_back(p);
    }
  }

  void Cost(const char* key, std::vector<CostTermSpec>& cost) {
    const YAML::Node node = Child(key);
    if (!node) return;
    const std::string path = Path(key);
    if (!node.IsMap() || node.size() == 0) Throw(node, path, "must be a mapping of cost terms to weights");
    cost.clear();
    for (auto it = node.begin(); it != node.end(); ++it) {
      const std::string name = it->first.Scalar();
      if (!Contains(CostTermNames(), name)) {
        Throw(it->first, path + "." + name, "unknown cost term (known: " + Join(CostTermNames()) + ")");
      }
      cost.push_back({name, Number(it->second, path + "." + name, AtLeast(0, "weight must be >= 0"))});
    }
  }

  void Plants(const char* key, std::vector<PlantVariant>& plants) {
    const YAML::Node list = Child(key);
    if (!list) return;
    const std::string path = Path(key);
    if (!list.IsSequence()) Throw(list, path, "must be a list of plants");
    plants.clear();
    for (std::size_t i = 0; i < list.size(); ++i) {
      const YAML::Node item = list[i];
      const std::string item_path = path + "[" + std::to_string(i) + "]";
      Keys(item, item_path, {"name", "scale", "set"});
      PlantVariant plant;
      plant.name = item["name"] ? String(item["name"], item_path + ".name") : "plant_" + std::to_string(i);
      if (const YAML::Node scale = item["scale"]) {
        if (!scale.IsMap()) Throw(scale, item_path + ".scale", "must be a mapping of scenario keys to factors");
        for (auto it = scale.begin(); it != scale.end(); ++it) {
          const std::string name = it->first.Scalar();
          plant.scale.emplace_back(name, Number(it->second, item_path + ".scale." + name, {0.0, true, kInf, "factor must be positive"}));
        }
      }
      if (const YAML::Node set = item["set"]) {
        if (!set.IsMap()) Throw(set, item_path + ".set", "must be a mapping of scenario keys to values");
        for (auto it = set.begin(); it != set.end(); ++it) {
          YAML::Emitter out;
          out << YAML::Flow << it->second;
          plant.set.emplace_back(it->first.Scalar(), out.c_str());
        }
      }
      plants.push_back(plant);
    }
  }

 private:
  struct Level {
    YAML::Node node;
    std::string path;
    std::vector<std::string> known;  // in the order of the walk, for messages
  };

  std::string Path(const std::string& key) const { return stack_.back().path + "." + key; }

  YAML::Node Child(const char* key) {
    stack_.back().known.push_back(key);
    const YAML::Node& node = stack_.back().node;
    return node[key];
  }

  void CheckUnknownKeys() const {
    const Level& level = stack_.back();
    Keys(level.node, level.path, level.known);
  }

  void Keys(const YAML::Node& node, const std::string& path, const std::vector<std::string>& known) const {
    if (!node.IsMap()) Throw(node, path, "must be a mapping of keys");
    for (auto it = node.begin(); it != node.end(); ++it) {
      if (!Contains(known, it->first.Scalar())) {
        Throw(it->first, path + "." + it->first.Scalar(), "unknown key (known here: " + Join(known) + ")");
      }
    }
  }
  double Number(const YAML::Node& node, const std::string& path, const Range& range) const {
    double x = 0;
    if (!node.IsScalar() || !YAML::convert<double>::decode(node, x) || !std::isfinite(x)) {
      Throw(node, path, "must be a number, got '" + (node.IsScalar() ? node.Scalar() : std::string("?")) + "'");
    }
    const std::string problem = RangeProblem(x, range);
    if (!problem.empty()) Throw(node, path, problem);
    return x;
  }
  bool Bool(const YAML::Node& node, const std::string& path) const {
    bool x = false;
    if (!node.IsScalar() || !YAML::convert<bool>::decode(node, x)) Throw(node, path, "must be true or false");
    return x;
  }
  std::string String(const YAML::Node& node, const std::string& path) const {
    if (!node.IsScalar()) Throw(node, path, "must be a string");
    return node.Scalar();
  }
  [[noreturn]] void Throw(const YAML::Node& node, const std::string& path, const std::string& what) const {
    const int line = node.Mark().line;
    throw std::invalid_argument(file_ + ":" + std::to_string(line < 0 ? 0 : line + 1) + ": " + path + ": " + what);
  }

  std::string file_;
  std::vector<Level> stack_;
};

// ---------------------------------------------------------------------------------------
// Writer: yaml-cpp's emitter, numbers as FormatNumber's text (yaml-cpp's own double
// output is not the shortest round-trip form).

class SpecWriter {
 public:
  SpecWriter() { out_ << YAML::BeginMap << YAML::Key << "tuning" << YAML::Value << YAML::BeginMap; }
  std::string Finish() {
    out_ << YAML::EndMap << YAML::EndMap;
    return std::string(out_.c_str()) + "\n";
  }

  void Group(const char* key, const std::function<void()>& f) {
    out_ << YAML::Key << key << YAML::Value << YAML::BeginMap;
    f();
    out_ << YAML::EndMap;
  }
  template <class T>
  void Value(const char* key, const T& value, const Range& = {}) {
    out_ << YAML::Key << key << YAML::Value;
    if constexpr (std::is_same_v<T, double>) {
      out_ << FormatNumber(value);
    } else {
      out_ << value;
    }
  }
  void Optional(const char* key, const std::optional<double>& value, const Range&) {
    out_ << YAML::Key << key << YAML::Value << (value ? FormatNumber(*value) : std::string("none"));
  }
  void Choice(const char* key, const std::string& value, const std::vector<std::string>&) { Value(key, value); }
  template <class E>
  void Enum(const char* key, const E& value, const std::vector<std::pair<const char*, E>>& names) {
    for (const auto& [name, e] : names) {
      if (e == value) Value(key, std::string(name));
    }
  }
  void Parameters(const char* key, const std::vector<TunedParameter>& parameters) {
    out_ << YAML::Key << key << YAML::Value << YAML::BeginMap;
    for (const TunedParameter& p : parameters) {
      out_ << YAML::Key << p.key << YAML::Value << YAML::Flow << YAML::BeginMap;
      Value("min", p.min);
      Value("max", p.max);
      Value("log", p.log_scale);
      out_ << YAML::EndMap;
    }
    out_ << YAML::EndMap;
  }
  void Cost(const char* key, const std::vector<CostTermSpec>& cost) {
    out_ << YAML::Key << key << YAML::Value << YAML::BeginMap;
    for (const CostTermSpec& c : cost) Value(c.name.c_str(), c.weight);
    out_ << YAML::EndMap;
  }
  void Plants(const char* key, const std::vector<PlantVariant>& plants) {
    out_ << YAML::Key << key << YAML::Value;
    if (plants.empty()) out_ << YAML::Flow;
    out_ << YAML::BeginSeq;
    for (const PlantVariant& plant : plants) {
      out_ << YAML::BeginMap;
      Value("name", plant.name);
      out_ << YAML::Key << "scale" << YAML::Value << YAML::Flow << YAML::BeginMap;
      for (const auto& [name, factor] : plant.scale) Value(name.c_str(), factor);
      out_ << YAML::EndMap << YAML::Key << "set" << YAML::Value << YAML::Flow << YAML::BeginMap;
      for (const auto& [name, text] : plant.set) out_ << YAML::Key << name << YAML::Value << YAML::Load(text);
      out_ << YAML::EndMap << YAML::EndMap;
    }
    out_ << YAML::EndSeq;
  }

 private:
  YAML::Emitter out_;
};

// ---------------------------------------------------------------------------------------
// Validator: the loader's checks on a spec made in code (or changed by options).

class SpecValidator {
 public:
  void Group(const char* key, const std::function<void()>& f) {
    path_.push_back(key);
    f();
    path_.pop_back();
  }
  template <class T>
  void Value(const char* key, const T& value, const Range& range = {}) {
    if constexpr (!std::is_same_v<T, bool>) Report(key, RangeProblem(static_cast<double>(value), range));
  }
  void Optional(const char* key, const std::optional<double>& value, const Range& range) {
    if (value) Report(key, RangeProblem(*value, range));
  }
  void Choice(const char* key, const std::string& value, const std::vector<std::string>& allowed) {
    if (!Contains(allowed, value)) Report(key, "must be one of " + Join(allowed) + ", got '" + value + "'");
  }
  template <class E>
  void Enum(const char*, const E&, const std::vector<std::pair<const char*, E>>&) {}
  void Parameters(const char* key, const std::vector<TunedParameter>& parameters) {
    if (parameters.empty()) Report(key, "at least one parameter is needed");
    std::set<std::string> keys;
    for (const TunedParameter& p : parameters) {
      Report(std::string(key) + "." + p.key, BoundsProblem(p));
      if (!keys.insert(p.key).second) Report(std::string(key) + "." + p.key, "given twice");
    }
  }
  void Cost(const char* key, const std::vector<CostTermSpec>& cost) {
    if (cost.empty()) Report(key, "at least one cost term is needed (known: " + Join(CostTermNames()) + ")");
    for (const CostTermSpec& c : cost) {
      const std::string path = std::string(key) + "." + c.name;
      if (!Contains(CostTermNames(), c.name)) Report(path, "unknown cost term (known: " + Join(CostTermNames()) + ")");
      Report(path, RangeProblem(c.weight, AtLeast(0, "weight must be >= 0")));
    }
  }
  void Plants(const char*, const std::vector<PlantVariant>&) {}  // the Evaluator applies them to the scenario

 private:
  void Report(const std::string& key, const std::string& problem) const {
    if (problem.empty()) return;
    std::string path = "tuning.";
    for (const std::string& p : path_) path += p + ".";
    throw std::invalid_argument(path + key + ": " + problem);
  }
  std::vector<std::string> path_;
};

}  // namespace

TuningSpec DefaultTuningSpec() {
  TuningSpec spec;
  spec.parameters = {{"controller.lambda", 1.0, 100.0, false},
                     {"controller.phi", 1e-4, 1.0, true},
                     {"controller.gamma", 1.0, 1e7, true}};
  spec.cost = {{"ise_joint", 1.0}};
  return spec;
}

const std::vector<std::string>& CostTermNames() {
  static const std::vector<std::string> names = {"ise_joint",      "itae_joint",    "ise_position",
                                                 "itae_position",  "voltage_effort", "chattering",
                                                 "reaching_time",  "steady_e_inf"};
  return names;
}
const std::vector<std::string>& GlobalAlgorithmNames() {
  static const std::vector<std::string> names = {"GN_DIRECT_L", "GN_ISRES", "GN_MLSL", "GN_MLSL_LDS", "none"};
  return names;
}
const std::vector<std::string>& LocalAlgorithmNames() {
  static const std::vector<std::string> names = {"LN_BOBYQA", "LN_COBYLA", "LN_SBPLX", "none"};
  return names;
}
bool AlgorithmSupportsConstraints(const std::string& algorithm) {
  return algorithm == "GN_ISRES" || algorithm == "LN_COBYLA";
}

void ValidateTuningSpec(const TuningSpec& spec) {
  TuningSpec copy = spec;
  SpecValidator validator;
  VisitTuningSpec(validator, copy);
  // Rules across keys.
  auto fail = [](const std::string& path, const std::string& what) {
    throw std::invalid_argument("tuning." + path + ": " + what);
  };
  const AlgorithmSpec& a = spec.algorithm;
  if (a.global == "none" && a.local == "none") fail("algorithm", "global and local are both none: nothing to run");
  if ((a.global == "GN_MLSL" || a.global == "GN_MLSL_LDS") && a.local == "none") {
    fail("algorithm.local", a.global + " needs a local method (LN_BOBYQA, LN_COBYLA or LN_SBPLX)");
  }
  if (spec.budget.max_evaluations < 1 + a.searches * ((a.global != "none") + (a.local != "none"))) {
    fail("budget.max_evaluations", "too small for " + std::to_string(a.searches) +
                                       " searches (at least one evaluation per phase and search, plus the start)");
  }
}

TuningProblem ParseTuningYaml(const std::string& text, const std::string& file_name, const std::string& directory) {
  TuningProblem problem;
  diagrams::ScenarioYamlOptions options;
  options.ignored_keys = {"tuning"};
  options.directory = directory;
  problem.scenario = diagrams::ParseScenarioYaml(text, file_name, diagrams::PaperScenario(), options);
  problem.spec = DefaultTuningSpec();
  const YAML::Node root = YAML::Load(text);  // valid: ParseScenarioYaml read it
  if (root.IsMap()) {
    if (const YAML::Node section = root["tuning"]) {
      SpecLoader loader(section, file_name);
      VisitTuningSpec(loader, problem.spec);
      loader.Finish();
    }
  }
  try {
    ValidateTuningSpec(problem.spec);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(file_name + ": " + e.what());
  }
  return problem;
}

TuningProblem LoadTuningFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::invalid_argument("cannot read the tuning file '" + path + "'");
  std::stringstream buffer;
  buffer << in.rdbuf();
  return ParseTuningYaml(buffer.str(), std::filesystem::path(path).filename().string(),
                         std::filesystem::absolute(path).parent_path().string());
}

std::string TuningSpecToYaml(const TuningSpec& spec) {
  TuningSpec copy = spec;
  SpecWriter writer;
  VisitTuningSpec(writer, copy);
  return writer.Finish();
}

}  // namespace rled::tuning
