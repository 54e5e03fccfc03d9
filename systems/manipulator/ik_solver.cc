#include "rled/systems/manipulator/ik_solver.h"

#include <stdexcept>

#include "rled/systems/manipulator/workspace.h"

namespace rled::manipulator {

void IkSolver::ThrowSeedSize(Eigen::Index size) const {
  throw std::invalid_argument("IkSolver " + Describe() + ": the seed has " + std::to_string(size) +
                              " entries, the arm " + std::to_string(num_joints()) + " joints");
}

namespace {
constexpr const char* kLm = "LevenbergMarquardtIkSolver";

// The workspace of one caller, and the solver it belongs to (its workspace points at that
// solver's chain).
struct LmScratch final : IkSolver::Scratch {
  LmScratch(const IkSolver* owner_in, const Chain& chain) : owner(owner_in), ws(chain) {}
  const IkSolver* owner;
  Workspace<double> ws;
};
}  // namespace

LmIkOptions LevenbergMarquardtIkSolver::BlockOptions() {
  LmIkOptions options;
  options.position_tolerance = 1e-12;
  options.orientation_tolerance = 1e-12;
  return options;
}

LevenbergMarquardtIkSolver::LevenbergMarquardtIkSolver(const Chain& chain, LmIkOptions options)
    : chain_(chain), options_(options) {
  CheckLmIkOptions(options_, kLm);
}

std::unique_ptr<IkSolver::Scratch> LevenbergMarquardtIkSolver::MakeScratch() const {
  return std::make_unique<LmScratch>(this, chain_);
}

bool LevenbergMarquardtIkSolver::DoSolve(const Eigen::Isometry3d& tool_pose, const JointVectord& seed,
                                         Scratch* scratch, JointVectord& q, std::string& why) const {
  auto* mine = dynamic_cast<LmScratch*>(scratch);
  if (mine == nullptr || mine->owner != this) {
    throw std::invalid_argument(std::string(kLm) + ": Solve needs a scratch made by this solver's MakeScratch, got " +
                                (scratch == nullptr ? "null" : "another solver's"));
  }
  // A pose that is not a rotation (not finite, or not orthonormal) is the block's input at
  // fault: a failure with the reason, like an unreachable one.
  try {
    CheckTargetPose(tool_pose, kLm);
  } catch (const std::invalid_argument& e) {
    why = e.what();
    return false;
  }
  const LmIkResult result = SolveLevenbergMarquardtIk(chain_, mine->ws, tool_pose, seed, options_);
  if (!result.converged()) {
    why = "the numeric IK (Levenberg–Marquardt from the seed) did not converge: " + result.reason(chain_);
    return false;
  }
  q = result.q;
  return true;
}

}  // namespace rled::manipulator
