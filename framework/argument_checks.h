#pragma once

// Constructor argument checks for blocks. Every message has the form
// "<Class> '<block name>': <what is wrong>", so that a user with many blocks of one kind
// in a diagram knows which one was built wrong, and what value it was given.

#include <cmath>
#include <stdexcept>
#include <string>

#include <Eigen/Core>

#include "rled/framework/number_format.h"

namespace rled {

[[noreturn]] inline void ThrowInvalidArgument(const char* cls, const std::string& name, const std::string& what) {
  throw std::invalid_argument(std::string(cls) + " '" + name + "': " + what);
}

/// A port or vector size must be at least 1 (rled ports have a fixed, non-zero size).
inline void CheckSize(const char* cls, const std::string& name, const char* what, long size) {
  if (size < 1) ThrowInvalidArgument(cls, name, std::string(what) + " = " + std::to_string(size) + " must be >= 1");
}

inline void CheckFinite(const char* cls, const std::string& name, const std::string& what, double value) {
  if (!std::isfinite(value)) ThrowInvalidArgument(cls, name, what + " = " + FormatNumber(value) + " is not finite");
}

/// Every element finite; the message names the first bad element, e.g. "amplitude[2]".
inline void CheckAllFinite(const char* cls, const std::string& name, const char* what,
                           const Eigen::Ref<const Eigen::VectorXd>& values) {
  for (Eigen::Index k = 0; k < values.size(); ++k) {
    if (!std::isfinite(values[k])) CheckFinite(cls, name, std::string(what) + "[" + std::to_string(k) + "]", values[k]);
  }
}

}  // namespace rled
