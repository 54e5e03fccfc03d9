#pragma once
/// Option checks shared by the controller blocks: messages name the block's class, its
/// name, the option and the value, e.g.
/// "SlidingModeController 'asmc': option lambda = -1 must be positive and finite".

#include <charconv>
#include <cmath>
#include <stdexcept>
#include <string>

namespace rled::controllers::internal {

inline std::string FormatDouble(double value) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof(buffer), value);
  return std::string(buffer, result.ptr);
}

[[noreturn]] inline void ThrowOption(const std::string& who, const std::string& option, double value,
                                     const char* requirement) {
  throw std::invalid_argument(who + ": option " + option + " = " + FormatDouble(value) + " " + requirement);
}

inline void CheckPositive(const std::string& who, const std::string& option, double value) {
  if (!(std::isfinite(value) && value > 0.0)) ThrowOption(who, option, value, "must be positive and finite");
}

inline void CheckNonNegative(const std::string& who, const std::string& option, double value) {
  if (!(std::isfinite(value) && value >= 0.0)) ThrowOption(who, option, value, "must be non-negative and finite");
}

inline void CheckFinite(const std::string& who, const std::string& option, double value) {
  if (!std::isfinite(value)) ThrowOption(who, option, value, "must be finite");
}

}  // namespace rled::controllers::internal
