#pragma once

// Argument checks shared by the disturbance sources' constructors. Not part of the
// public API. Every message has the form "<Class> '<block name>': <what is wrong>",
// as the primitives' (framework/primitives/primitive_checks.h).

#include <charconv>
#include <cmath>
#include <stdexcept>
#include <string>

#include <Eigen/Core>

namespace rled::disturbances_internal {

/// Shortest text that reads back to the same double ("0.1", "nan", "-inf").
inline std::string FormatDouble(double value) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof(buffer), value);
  return std::string(buffer, result.ptr);
}

[[noreturn]] inline void ThrowInvalid(const char* cls, const std::string& name, const std::string& what) {
  throw std::invalid_argument(std::string(cls) + " '" + name + "': " + what);
}

inline void CheckSize(const char* cls, const std::string& name, const char* what, long size) {
  if (size < 1) ThrowInvalid(cls, name, std::string(what) + " = " + std::to_string(size) + " must be >= 1");
}

inline void CheckFinite(const char* cls, const std::string& name, const std::string& what, double value) {
  if (!std::isfinite(value)) ThrowInvalid(cls, name, what + " = " + FormatDouble(value) + " is not finite");
}

inline void CheckAllFinite(const char* cls, const std::string& name, const char* what,
                           const Eigen::Ref<const Eigen::VectorXd>& values) {
  for (Eigen::Index k = 0; k < values.size(); ++k)
    if (!std::isfinite(values[k]))
      CheckFinite(cls, name, std::string(what) + "[" + std::to_string(k) + "]", values[k]);
}

}  // namespace rled::disturbances_internal
