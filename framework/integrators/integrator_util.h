#pragma once

// Internal to the integrators (not public API): how a fixed-step method picks the
// length of its next step, and when a context still holds an integrator's last point.

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <sstream>
#include <string>

namespace rled::internal {

/// Whether `context_time` is the time an integrator last stepped to, allowing the
/// few ulps by which the Simulator may move the clock without integrating over a
/// negligible gap (the same bound as its SameTime()). The state itself must then
/// be unchanged for the integrator to keep its history.
inline bool IsSameTime(double context_time, double last_time) {
  return std::abs(context_time - last_time) <=
         8.0 * std::numeric_limits<double>::epsilon() * std::max(1.0, std::abs(last_time));
}

/// Fixed-step methods may stretch their last step before t_stop by up to this
/// factor. Without it, rounding in t accumulated over many steps leaves slivers
/// such as 1e-18 s before an event, which cost a whole step and add nothing.
inline constexpr double kMaxStepStretch = 1.01;

/// The step from `t` toward `t_stop` for nominal step `h`, and the time it lands
/// on: exactly `t_stop` whenever the step reaches it, so that events are hit
/// bitwise rather than approximately.
struct FixedStep {
  double h;
  double t_end;
};

inline FixedStep ChooseFixedStep(double t, double t_stop, double h) {
  const double remaining = t_stop - t;
  if (remaining <= kMaxStepStretch * h) return {remaining, t_stop};
  return {h, t + h};
}

/// `value` with as few significant digits as read back to the same double (at most
/// 17, i.e. %.17g, which always round-trips): 1e-9 prints as "1e-09", not as
/// std::to_string's "0.000000" nor as %.17g's "1.0000000000000001e-09".
inline std::string FormatShortest(double value) {
  std::string text;
  for (int precision = 15; precision <= 17; ++precision) {
    std::ostringstream s;
    s.precision(precision);
    s << value;
    text = s.str();
    if (!std::isfinite(value) || std::strtod(text.c_str(), nullptr) == value) break;
  }
  return text;
}

}  // namespace rled::internal
