#include "rled/systems/manipulator/ik_path_tracker.h"

#include <stdexcept>
#include <utility>

namespace rled::manipulator {

IkPathTracker::IkPathTracker(GeometricInverseKinematics ik, int solution_number)
    : ik_(std::move(ik)), solution_number_(solution_number) {
  BranchOfSolution(solution_number);  // throws std::out_of_range outside 1..8
}

IkTrackingResult IkPathTracker::Track(const Eigen::Isometry3d& tool_pose) {
  IkTrackingResult out;
  out.ik = previous_ ? ik_.Solve(tool_pose, *previous_) : ik_.Solve(tool_pose);
  if (!out.ik.has_solution(solution_number_)) {
    out.has_solution = false;
    if (previous_) out.q = *previous_;
    return out;
  }
  Vector6d q = out.ik.solutions[static_cast<size_t>(solution_number_ - 1)];
  if (previous_) {
    for (int j = 0; j < 6; ++j) q[j] = (*previous_)[j] + WrapAngle(q[j] - (*previous_)[j]);
  }
  previous_ = q;
  out.has_solution = true;
  out.q = q;
  return out;
}

}  // namespace rled::manipulator
