#pragma once

#include <charconv>
#include <string>

namespace rled {

/// The shortest text that reads back to the same double ("0.1", "1e-07", "nan", "-inf"),
/// so that an error message shows the exact offending value, not a 6-digit rounding of
/// it (std::to_string(1e-7) is "0.000000").
inline std::string FormatNumber(double value) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof(buffer), value);
  return std::string(buffer, result.ptr);
}

}  // namespace rled
