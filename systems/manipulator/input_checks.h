#pragma once
/// Checks of the algorithms' arguments: misuse throws std::invalid_argument with a
/// message that names the algorithm, the argument, the sizes or the joint and the value.
/// The checks allocate nothing unless they throw.

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

#include "rled/systems/manipulator/chain.h"
#include "rled/systems/manipulator/types.h"
#include "rled/systems/manipulator/workspace.h"

namespace rled::manipulator::internal {

template <class S>
void CheckWorkspace(const Chain& chain, const Workspace<S>& ws, const char* algorithm) {
  if (ws.chain != &chain) {
    throw std::invalid_argument(std::string(algorithm) + ": the workspace was made for another chain than '" +
                                chain.name() + "'; make one with Workspace(chain)");
  }
}

/// Whether every value of x is finite, without a branch per element: x_i · 0 is 0 for a
/// finite x_i and NaN for ±∞ or NaN, so the sum is 0 exactly when all are finite. Every
/// algorithm checks its arguments on every call; the loop that names the culprit runs
/// only when this fails.
template <class Derived>
bool AllFinite(const Eigen::MatrixBase<Derived>& x) {
  double probe = 0.0;
  for (Eigen::Index i = 0; i < x.size(); ++i) probe += ValueOf(x(i)) * 0.0;
  return probe == 0.0;
}

template <class Derived>
void CheckJointVector(const Chain& chain, const Eigen::MatrixBase<Derived>& x, const char* argument,
                      const char* algorithm) {
  if (x.size() != chain.num_joints() || (x.cols() != 1 && x.rows() != 1)) {
    std::ostringstream message;
    message << algorithm << ": " << argument << " has size " << x.size();
    if (x.cols() != 1 && x.rows() != 1) message << " (" << x.rows() << " by " << x.cols() << ")";
    message << " but chain '" << chain.name() << "' has " << chain.num_joints() << " joints";
    throw std::invalid_argument(message.str());
  }
  if (AllFinite(x)) return;
  for (Eigen::Index i = 0; i < x.size(); ++i) {
    const double value = ValueOf(x(i));
    if (!std::isfinite(value)) {
      std::ostringstream message;
      message << algorithm << ": " << argument << "[" << i << "] (" << chain.JointLabel(static_cast<int>(i))
              << ") is " << value;
      throw std::invalid_argument(message.str());
    }
  }
}

template <class Derived>
void CheckFiniteVector(const Eigen::MatrixBase<Derived>& x, Eigen::Index expected_size, const char* argument,
                       const char* algorithm) {
  if (x.size() != expected_size) {
    std::ostringstream message;
    message << algorithm << ": " << argument << " has size " << x.size() << " but must have size " << expected_size;
    throw std::invalid_argument(message.str());
  }
  if (AllFinite(x)) return;
  for (Eigen::Index i = 0; i < x.size(); ++i) {
    const double value = ValueOf(x(i));
    if (!std::isfinite(value)) {
      std::ostringstream message;
      message << algorithm << ": " << argument << "[" << i << "] is " << value;
      throw std::invalid_argument(message.str());
    }
  }
}

}  // namespace rled::manipulator::internal
