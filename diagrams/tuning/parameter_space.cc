#include "rled/diagrams/tuning/parameter_space.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <map>
#include <optional>
#include <regex>
#include <stdexcept>

#include "rled/diagrams/scenario_yaml.h"

namespace rled::tuning {
namespace {

std::string Number(double x) {
  char buffer[64];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, x);
  return std::string(buffer, result.ptr);
}

std::optional<double> ParseNumber(const std::string& text) {
  double x = 0;
  const char* end = text.data() + text.size();
  const auto result = std::from_chars(text.data(), end, x);
  if (result.ec != std::errc() || result.ptr != end) return std::nullopt;
  return x;
}

// "[1, 2.5, 3]" → numbers; nullopt if not a flat list of numbers.
std::optional<std::vector<double>> ParseNumberList(const std::string& text) {
  if (text.size() < 2 || text.front() != '[' || text.back() != ']') return std::nullopt;
  std::vector<double> out;
  std::string item;
  for (std::size_t i = 1; i < text.size(); ++i) {
    const char c = text[i];
    if (c == ',' || c == ']') {
      item.erase(0, item.find_first_not_of(' '));
      item.erase(item.find_last_not_of(' ') + 1);
      if (item.empty() && c == ']' && out.empty()) return out;
      const std::optional<double> x = ParseNumber(item);
      if (!x) return std::nullopt;
      out.push_back(*x);
      item.clear();
    } else {
      item += c;
    }
  }
  return out;
}

std::string FormatList(const std::vector<double>& xs) {
  std::string out = "[";
  for (std::size_t i = 0; i < xs.size(); ++i) out += (i ? ", " : "") + Number(xs[i]);
  return out + "]";
}

// "motors.R[2]" → ("motors.R", 2); "controller.phi" → ("controller.phi", -1).
std::pair<std::string, int> SplitIndex(const std::string& key) {
  static const std::regex indexed(R"(^(.*)\[([0-9]+)\]$)");
  std::smatch m;
  if (std::regex_match(key, m, indexed)) return {m[1].str(), std::stoi(m[2].str())};
  return {key, -1};
}

std::optional<std::string> FlatValue(const diagrams::Scenario& scenario, const std::string& key) {
  for (const auto& [k, v] : diagrams::FlattenScenario(scenario)) {
    if (k == key) return v;
  }
  return std::nullopt;
}

std::string KnownKeysText(const diagrams::Scenario& scenario) {
  std::string out;
  for (const auto& [k, v] : diagrams::FlattenScenario(scenario)) {
    std::string item;
    if (ParseNumber(v)) {
      item = k;
    } else if (auto list = ParseNumberList(v); list && !list->empty()) {
      item = k + "[0.." + std::to_string(list->size() - 1) + "]";
    } else {
      continue;
    }
    out += (out.empty() ? "" : ", ") + item;
  }
  return out;
}

// The message of a scenario error without the "<file>:<line>: " of the generated text.
std::string StripLocation(const std::string& message) {
  static const std::regex prefix(R"(^tuning values(:[0-9]+)?: (scenario: )?)");
  return std::regex_replace(message, prefix, "");
}

}  // namespace

diagrams::Scenario SetScenarioValues(const diagrams::Scenario& base,
                                     const std::vector<std::pair<std::string, std::string>>& values) {
  if (values.empty()) return base;
  // (path, value text) in order; vector elements of one path edit one list.
  std::vector<std::pair<std::string, std::string>> assignments;
  std::map<std::string, std::vector<double>> lists;
  for (const auto& [key, text] : values) {
    auto [path, index] = SplitIndex(key);
    if (index >= 0) {
      if (lists.count(path) == 0) {
        const std::optional<std::string> current = FlatValue(base, path);
        std::optional<std::vector<double>> list = current ? ParseNumberList(*current) : std::nullopt;
        if (!list || index >= static_cast<int>(list->size())) {
          throw std::invalid_argument(key + ": unknown key (numeric keys: " + KnownKeysText(base) + ")");
        }
        lists[path] = *list;
        assignments.emplace_back(path, "");
      }
      std::vector<double>& list = lists[path];
      if (index >= static_cast<int>(list.size())) {
        throw std::invalid_argument(key + ": unknown key (numeric keys: " + KnownKeysText(base) + ")");
      }
      const std::optional<double> x = ParseNumber(text);
      if (!x) throw std::invalid_argument(key + ": must be a number, got '" + text + "'");
      list[static_cast<std::size_t>(index)] = *x;
    } else {
      if (!FlatValue(base, path)) {
        throw std::invalid_argument(key + ": unknown key (numeric keys: " + KnownKeysText(base) + ")");
      }
      assignments.emplace_back(path, text);
    }
  }
  YAML::Node root(YAML::NodeType::Map);
  for (const auto& [path, text] : assignments) {
    const std::string value_text = lists.count(path) ? FormatList(lists[path]) : text;
    // Nested mapping a: {b: {c: value}}.
    YAML::Node node = root;
    std::size_t start = 0;
    while (true) {
      const std::size_t dot = path.find('.', start);
      const std::string part = path.substr(start, dot == std::string::npos ? std::string::npos : dot - start);
      if (dot == std::string::npos) {
        node[part] = YAML::Load(value_text);
        break;
      }
      YAML::Node child = node[part];
      node.reset(child);
      start = dot + 1;
    }
  }
  YAML::Emitter out;
  out << root;
  try {
    return diagrams::ParseScenarioYaml(out.c_str(), "tuning values", base);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(StripLocation(e.what()));
  }
}

diagrams::Scenario ScaleScenarioValue(const diagrams::Scenario& base, const std::string& key, double factor) {
  const auto [path, index] = SplitIndex(key);
  const std::optional<std::string> current = FlatValue(base, path);
  if (!current) throw std::invalid_argument(key + ": unknown key (numeric keys: " + KnownKeysText(base) + ")");
  if (const std::optional<double> x = ParseNumber(*current); x && index < 0) {
    return SetScenarioValues(base, {{key, Number(*x * factor)}});
  }
  std::optional<std::vector<double>> list = ParseNumberList(*current);
  if (!list || index >= static_cast<int>(list->size())) {
    throw std::invalid_argument(key + ": not a number or a list of numbers, cannot be scaled");
  }
  for (std::size_t i = 0; i < list->size(); ++i) {
    if (index < 0 || static_cast<int>(i) == index) (*list)[i] *= factor;
  }
  return SetScenarioValues(base, {{path, FormatList(*list)}});
}

std::vector<std::string> NumericScenarioKeys(const diagrams::Scenario& scenario) {
  std::vector<std::string> keys;
  for (const auto& [k, v] : diagrams::FlattenScenario(scenario)) {
    if (ParseNumber(v)) {
      keys.push_back(k);
    } else if (auto list = ParseNumberList(v)) {
      for (std::size_t i = 0; i < list->size(); ++i) keys.push_back(k + "[" + std::to_string(i) + "]");
    }
  }
  return keys;
}

double GetScenarioValue(const diagrams::Scenario& scenario, const std::string& key) {
  const auto [path, index] = SplitIndex(key);
  const std::optional<std::string> text = FlatValue(scenario, path);
  if (text) {
    if (index < 0) {
      if (const std::optional<double> x = ParseNumber(*text)) return *x;
    } else if (auto list = ParseNumberList(*text); list && index < static_cast<int>(list->size())) {
      return (*list)[static_cast<std::size_t>(index)];
    }
  }
  throw std::invalid_argument(key + ": unknown parameter (numeric keys: " + KnownKeysText(scenario) + ")");
}

ParameterSpace::ParameterSpace(std::vector<TunedParameter> parameters, const diagrams::Scenario& base)
    : parameters_(std::move(parameters)) {
  if (parameters_.empty()) throw std::invalid_argument("tuning.parameters: at least one parameter is needed");
  for (const TunedParameter& p : parameters_) {
    const std::string path = "tuning.parameters." + p.key;
    try {
      GetScenarioValue(base, p.key);
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument("tuning.parameters." + std::string(e.what()));
    }
    if (!(p.min < p.max)) {
      throw std::invalid_argument(path + ": min must be below max (inverted or empty bounds), got min " +
                                  Number(p.min) + ", max " + Number(p.max));
    }
    if (p.log_scale && !(p.min > 0)) {
      throw std::invalid_argument(path + ": a log-scaled parameter needs min > 0, got min " + Number(p.min));
    }
    for (const auto& [what, x] : {std::pair{"min", p.min}, std::pair{"max", p.max}}) {
      try {
        SetScenarioValues(base, {{p.key, Number(x)}});
      } catch (const std::invalid_argument& e) {
        throw std::invalid_argument(path + ": infeasible bound " + what + " = " + Number(x) + ": " + e.what());
      }
    }
  }
}

std::vector<std::string> ParameterSpace::names() const {
  std::vector<std::string> out;
  for (const TunedParameter& p : parameters_) out.push_back(p.key);
  return out;
}

std::vector<double> ParameterSpace::FromUnit(const std::vector<double>& u) const {
  std::vector<double> x(parameters_.size());
  for (std::size_t i = 0; i < parameters_.size(); ++i) {
    const TunedParameter& p = parameters_[i];
    const double t = std::clamp(u.at(i), 0.0, 1.0);
    x[i] = p.log_scale ? std::exp(std::log(p.min) + t * (std::log(p.max) - std::log(p.min)))
                       : p.min + t * (p.max - p.min);
    x[i] = std::clamp(x[i], p.min, p.max);
  }
  return x;
}

std::vector<double> ParameterSpace::ToUnit(const std::vector<double>& x) const {
  std::vector<double> u(parameters_.size());
  for (std::size_t i = 0; i < parameters_.size(); ++i) {
    const TunedParameter& p = parameters_[i];
    const double xi = std::clamp(x.at(i), p.min, p.max);
    u[i] = p.log_scale ? (std::log(xi) - std::log(p.min)) / (std::log(p.max) - std::log(p.min))
                       : (xi - p.min) / (p.max - p.min);
    u[i] = std::clamp(u[i], 0.0, 1.0);
  }
  return u;
}

diagrams::Scenario ParameterSpace::Apply(const diagrams::Scenario& base, const std::vector<double>& x) const {
  std::vector<std::pair<std::string, std::string>> values;
  for (std::size_t i = 0; i < parameters_.size(); ++i) values.emplace_back(parameters_[i].key, Number(x.at(i)));
  return SetScenarioValues(base, values);
}

std::vector<double> ParameterSpace::ValuesIn(const diagrams::Scenario& scenario) const {
  std::vector<double> x;
  for (const TunedParameter& p : parameters_) x.push_back(GetScenarioValue(scenario, p.key));
  return x;
}

}  // namespace rled::tuning
