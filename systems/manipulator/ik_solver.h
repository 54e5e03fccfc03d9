#pragma once
/// What the IK block (JointSpaceReference) asks of an inverse kinematics: the joint angles
/// of one tool pose, near a seed. One interface for the two kinds of solver
/// (docs/manipulator.md, "Inverse kinematics for the IK block"):
///  - analytic (closed form, all solutions numbered, e.g. GeometricInverseKinematics for the
///    paper's arm): AnalyticIkSolver tracks one solution number; the seed is not used, and
///    the block puts each angle on the 2π branch nearest its unwrap reference;
///  - numeric (any chain; LevenbergMarquardtIkSolver, or NumericIkSolver over Ipopt): the
///    solution the seed leads to. The IK block seeds it with its
///    unwrap reference, a discrete state, so that q_d stays a function of (t, inputs,
///    discrete state): a non-redundant arm's solution near the seed is locally unique, so
///    q_d does not jump when the reference moves (it changes within the solver's tolerance).
///    From a seed farther away the solve can reach another IK branch (the elbow flipped), so
///    each solver declares the seed distance it handles (max_seed_offset), and the block
///    keeps its reference within it and rejects a solution beyond it.
/// diagrams/ik_factory.h chooses one for the scenario's arm.

#include <limits>
#include <memory>
#include <string>
#include <utility>

#include <Eigen/Geometry>

#include "rled/systems/manipulator/chain.h"
#include "rled/systems/manipulator/inverse_kinematics.h"
#include "rled/systems/manipulator/levenberg_marquardt_ik.h"
#include "rled/systems/manipulator/numeric_inverse_kinematics.h"
#include "rled/systems/manipulator/types.h"

namespace rled::manipulator {

class IkSolver {
 public:
  /// One caller's mutable memory for Solve (e.g. a kinematics workspace): the solver itself
  /// is const and shared by every context of a diagram, so whatever a solve writes lives
  /// here, one per context (or thread). Made by MakeScratch of the solver that uses it.
  class Scratch {
   public:
    virtual ~Scratch() = default;
  };

  virtual ~IkSolver() = default;
  /// The arm's number of joints (every q and seed has this many entries).
  virtual int num_joints() const = 0;
  /// "analytic solution 2 (GeometricInverseKinematics)", for messages.
  virtual std::string Describe() const = 0;
  /// The per-joint distance ‖q − seed‖∞ (rad) within which Solve returns the solution on
  /// the seed's IK branch, the one nearest the seed: a solution farther from its seed may be
  /// another branch. +∞ for a solver that does not use the seed (an analytic one tracks its
  /// solution number). The IK block keeps its seed within this distance of q_d and fails
  /// on a solution beyond it (JointSpaceReference).
  virtual double max_seed_offset() const = 0;
  /// A new scratch for Solve, or null when the solver needs none (then Solve takes null).
  /// Allocates: make it once per caller, at context creation.
  virtual std::unique_ptr<Scratch> MakeScratch() const { return nullptr; }

  /// Writes the solution for `tool_pose` (base frame) to `q` and returns true; or returns
  /// false and says why in `why` (the only case that may allocate). `scratch` is one this
  /// solver's MakeScratch made (null if it makes none), used by one caller at a time.
  /// Throws std::invalid_argument if the seed's size is not num_joints(), or if this solver
  /// uses a scratch and `scratch` is not one it made.
  bool Solve(const Eigen::Isometry3d& tool_pose, const JointVectord& seed, Scratch* scratch, JointVectord& q,
             std::string& why) const {
    if (seed.size() != num_joints()) ThrowSeedSize(seed.size());
    return DoSolve(tool_pose, seed, scratch, q, why);
  }
  /// The same for a one-off solve (the initial q of a scenario, a test): makes a scratch
  /// for this call, so it allocates.
  bool Solve(const Eigen::Isometry3d& tool_pose, const JointVectord& seed, JointVectord& q, std::string& why) const {
    const std::unique_ptr<Scratch> scratch = MakeScratch();
    return Solve(tool_pose, seed, scratch.get(), q, why);
  }

 protected:
  /// Solve's work; `scratch` is as Solve says.
  virtual bool DoSolve(const Eigen::Isometry3d& tool_pose, const JointVectord& seed, Scratch* scratch,
                       JointVectord& q, std::string& why) const = 0;

 private:
  [[noreturn]] void ThrowSeedSize(Eigen::Index size) const;
};

/// Owns one caller's IkSolver::Scratch, e.g. in a block's per-context record. Records are
/// copied into each new context from the block's initial value (LeafSystem::DeclareRecord),
/// so a copy makes a fresh scratch from the solver instead of sharing or copying the
/// source's: two contexts never write the same scratch. A move takes it over.
class IkScratch {
 public:
  /// Makes `solver`'s scratch (allocates); `solver` must not be null.
  explicit IkScratch(std::shared_ptr<const IkSolver> solver)
      : solver_(std::move(solver)), scratch_(solver_->MakeScratch()) {}
  IkScratch(const IkScratch& other)
      : solver_(other.solver_), scratch_(solver_ ? solver_->MakeScratch() : nullptr) {}
  IkScratch& operator=(const IkScratch& other) {
    if (this != &other) {
      solver_ = other.solver_;
      scratch_ = solver_ ? solver_->MakeScratch() : nullptr;
    }
    return *this;
  }
  IkScratch(IkScratch&&) noexcept = default;
  IkScratch& operator=(IkScratch&&) noexcept = default;
  ~IkScratch() = default;

  /// The scratch to pass to the solver's Solve (null if it makes none).
  IkSolver::Scratch* get() const { return scratch_.get(); }

 private:
  std::shared_ptr<const IkSolver> solver_;
  std::unique_ptr<IkSolver::Scratch> scratch_;
};

/// An analytic solver with SolveOne(pose, number) → IkResult (GeometricInverseKinematics,
/// and the solvers of the same method shape), tracking solution `solution_number` (1..8).
/// Solve allocates nothing unless it fails.
template <class Analytic>
class AnalyticIkSolver final : public IkSolver {
 public:
  /// Throws std::out_of_range if solution_number is not 1..8.
  AnalyticIkSolver(Analytic solver, int solution_number, std::string name)
      : solver_(std::move(solver)), number_(solution_number), name_(std::move(name)) {
    BranchOfSolution(solution_number);
  }
  int num_joints() const override { return 6; }
  std::string Describe() const override {
    return "analytic solution " + std::to_string(number_) + " (" + name_ + ")";
  }
  /// The seed is not used: every seed gives the tracked solution.
  double max_seed_offset() const override { return std::numeric_limits<double>::infinity(); }
  const Analytic& solver() const { return solver_; }
  int solution_number() const { return number_; }

 protected:
  bool DoSolve(const Eigen::Isometry3d& tool_pose, const JointVectord&, Scratch*, JointVectord& q,
               std::string& why) const override {
    const IkResult ik = solver_.SolveOne(tool_pose, number_);
    if (ik.status != IkStatus::kSolved || !ik.has_solution(number_)) {
      why = "the desired pose has no usable IK solution " + std::to_string(number_) + " (" +
            std::string(ToString(ik.status)) + ": " + ik.reason() + ")";
      return false;
    }
    q = ik.solutions[static_cast<size_t>(number_ - 1)];
    return true;
  }

 private:
  Analytic solver_;
  int number_;
  std::string name_;
};

/// The numeric solver of the IK block for a 6-joint arm without a closed form: one
/// Levenberg–Marquardt solve (SolveLevenbergMarquardtIk, levenberg_marquardt_ik.h) from the
/// seed, within the joint limits. Its scratch is the kinematics workspace; with it, Solve
/// allocates nothing unless it fails (LmIkResult::reason names the status and the joint
/// at its limit).
///
/// The seed is the IK block's unwrap reference, a q_d of the same path. A non-redundant
/// arm's solution is locally unique away from its singular postures, and every seed within
/// π/4 (2-norm) of it leads to it; but a few corners of the π/4 box per joint are about as
/// near another solution (the elbow flipped) and lead there. Within the box of
/// kMaxSeedOffset every seed leads to the solution (docs/manipulator.md, "Inverse
/// kinematics for the IK block"; tests/systems/manipulator/ik_solver_test.cc).
class LevenbergMarquardtIkSolver final : public IkSolver {
 public:
  /// max_seed_offset: 0.3 rad. On random well-conditioned postures of the test arms (the
  /// offset-wrist arm, the Panda with joint 3 locked) no seed of the 0.5 rad box reaches
  /// another branch, and some of the 0.6 rad box do on the Panda; 0.3 rad keeps a margin of
  /// 2 to those.
  static constexpr double kMaxSeedOffset = 0.3;

  /// The tolerances of the IK block: 1e-12 m and 1e-12 rad. The joint error of a converged
  /// solve is about ‖J⁻¹‖ times the pose error, so for ‖J⁻¹‖ up to 100 q_d is right to
  /// 1e-10 rad, far below the steady error the ASMC's boundary layer allows (Φ/λ²,
  /// docs/model.md §3), and seeds within π/4 agree to that. The tolerance stays 1000× above
  /// the forward kinematics' rounding (1e-15 m for a 1 m arm), so a reachable pose
  /// converges rather than stalling on rounding; and LM's last steps are Newton's
  /// (quadratic), so it costs about one iteration more than a 1e-9 tolerance.
  static LmIkOptions BlockOptions();

  /// Copies `chain` (its joint limits are respected when options say so). Throws
  /// std::invalid_argument naming the option (CheckLmIkOptions) if one is out of range.
  explicit LevenbergMarquardtIkSolver(const Chain& chain, LmIkOptions options = BlockOptions());
  // Scratches point at chain_: the solver stays where it was made.
  LevenbergMarquardtIkSolver(const LevenbergMarquardtIkSolver&) = delete;
  LevenbergMarquardtIkSolver& operator=(const LevenbergMarquardtIkSolver&) = delete;

  int num_joints() const override { return chain_.num_joints(); }
  std::string Describe() const override { return "numeric (Levenberg–Marquardt from the seed)"; }
  double max_seed_offset() const override { return kMaxSeedOffset; }
  /// A workspace of the chain.
  std::unique_ptr<Scratch> MakeScratch() const override;

  const Chain& chain() const { return chain_; }
  const LmIkOptions& options() const { return options_; }

 protected:
  bool DoSolve(const Eigen::Isometry3d& tool_pose, const JointVectord& seed, Scratch* scratch, JointVectord& q,
               std::string& why) const override;

 private:
  Chain chain_;
  LmIkOptions options_;
};

/// NumericInverseKinematics (Ipopt) from the seed: a second, independent numeric solver
/// behind the same interface (the tests check LevenbergMarquardtIkSolver against it), and
/// the one to extend for a constrained IK (limits plus a cost). Each Solve allocates
/// (Ipopt's application) and takes milliseconds; it needs no scratch.
class NumericIkSolver final : public IkSolver {
 public:
  explicit NumericIkSolver(const Chain& chain, NumericIkOptions options = {}) : ik_(chain, options) {}
  int num_joints() const override { return ik_.chain().num_joints(); }
  std::string Describe() const override { return "numeric (NumericInverseKinematics, Ipopt)"; }
  /// LM's: a local solve of the same least-squares pose error from the same seed, which the
  /// tests check reaches LM's solution (its own solves cost too much to measure the box on
  /// 100,000 seeds).
  double max_seed_offset() const override { return LevenbergMarquardtIkSolver::kMaxSeedOffset; }

 protected:
  bool DoSolve(const Eigen::Isometry3d& tool_pose, const JointVectord& seed, Scratch*, JointVectord& q,
               std::string& why) const override {
    const NumericIkResult result = ik_.Solve(tool_pose, seed);
    if (!result.converged()) {
      why = "the numeric IK did not converge from the seed: " + result.reason;
      return false;
    }
    q = result.q;
    return true;
  }

 private:
  NumericInverseKinematics ik_;
};

}  // namespace rled::manipulator
