#pragma once

// Argument checks shared by the primitive blocks' constructors. Not part of the public
// API: every message has the form "<Class> '<block name>': <what is wrong>", so that a
// user with many gains in one diagram knows which one was built wrong.

#include <charconv>
#include <cmath>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "rled/framework/primitives/port_spec.h"

namespace rled::primitives_internal {

/// Shortest text that reads back to the same double ("0.1", "nan", "-inf"), so that an
/// error message shows the exact offending value, not a 6-digit rounding of it.
inline std::string FormatDouble(double value) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof(buffer), value);
  return std::string(buffer, result.ptr);
}

[[noreturn]] inline void ThrowInvalid(const char* cls, const std::string& name, const std::string& what) {
  throw std::invalid_argument(std::string(cls) + " '" + name + "': " + what);
}

/// A port or vector size must be at least 1 (rled ports have a fixed, non-zero size).
inline void CheckSize(const char* cls, const std::string& name, const char* what, long size) {
  if (size < 1) ThrowInvalid(cls, name, std::string(what) + " = " + std::to_string(size) + " must be >= 1");
}

inline void CheckFinite(const char* cls, const std::string& name, const std::string& what, double value) {
  if (!std::isfinite(value)) ThrowInvalid(cls, name, what + " = " + FormatDouble(value) + " is not finite");
}

/// Port names given by the user: non-empty, unique, and each size >= 1.
inline void CheckPortSpecs(const char* cls, const std::string& name, const char* what,
                           const std::vector<PortSpec>& ports) {
  if (ports.empty()) ThrowInvalid(cls, name, std::string("needs at least one ") + what + " port");
  std::set<std::string> seen;
  for (std::size_t i = 0; i < ports.size(); ++i) {
    const std::string where = std::string(what) + " " + std::to_string(i);
    if (ports[i].name.empty()) ThrowInvalid(cls, name, where + " has an empty name");
    if (!seen.insert(ports[i].name).second)
      ThrowInvalid(cls, name, where + ": port name '" + ports[i].name + "' is used twice");
    if (ports[i].size < 1)
      ThrowInvalid(cls, name, where + " '" + ports[i].name + "' has size " + std::to_string(ports[i].size) +
                                  "; must be >= 1");
  }
}

/// {size_0, size_1, ...} -> {{prefix0, size_0}, {prefix1, size_1}, ...}.
inline std::vector<PortSpec> NumberedPorts(const char* prefix, const std::vector<int>& sizes) {
  std::vector<PortSpec> ports;
  ports.reserve(sizes.size());
  for (std::size_t i = 0; i < sizes.size(); ++i) ports.push_back({prefix + std::to_string(i), sizes[i]});
  return ports;
}

}  // namespace rled::primitives_internal
