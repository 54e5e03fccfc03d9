#pragma once

#include <stdexcept>
#include <string>

namespace rled {

/// A run-time failure of a simulation: NaN or Inf in the state or its derivatives,
/// an integrator that cannot meet its tolerance, a block that finds its inputs
/// meaningless. Carries the simulated time and the path of the system at fault, so
/// that a caller (e.g. the tuner) can log the reason and go on.
///
/// Misuse of the API (wrong sizes, bad wiring, a foreign context) throws
/// std::logic_error or std::invalid_argument instead: those are bugs, not outcomes.
class SimulationError : public std::runtime_error {
 public:
  SimulationError(const std::string& message, double time, std::string system_path)
      : std::runtime_error(message), time_(time), system_path_(std::move(system_path)) {}

  /// Simulated time (s) at which the failure was detected.
  double time() const { return time_; }
  /// Path of the system at fault, e.g. "rled/arm"; empty when not attributable.
  const std::string& system_path() const { return system_path_; }

 private:
  double time_;
  std::string system_path_;
};

}  // namespace rled
