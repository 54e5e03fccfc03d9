#pragma once

#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "rled/framework/leaf_system.h"
#include "rled/systems/manipulator/chain.h"
#include "rled/systems/manipulator/ik_solver.h"
#include "rled/systems/manipulator/inverse_kinematics.h"
#include "rled/systems/manipulator/joint_lock.h"
#include "rled/systems/manipulator/operational_space.h"
#include "rled/systems/manipulator/types.h"
#include "rled/systems/manipulator/joint_space_reference_table.h"

namespace rled::manipulator {

/// Settings of JointSpaceReference.
struct JointSpaceReferenceOptions {
  /// The IK solution tracked along the path, 1..8 (docs/model.md §1; the paper tracks 2).
  int solution_number = 2;
  /// Compute q⃛_d = J⁻¹ (x⃛_d − 2 J̇ q̈_d − J̈ q̇_d) from a "jerk" input. false: the block has
  /// no "jerk" input, "qdddot_d" is zero and J̈ is never computed (the jerk-free laws
  /// (54)/(55) of docs/model.md §3).
  bool with_jerk = false;
  /// Period (s) of the discrete update that checks the unwrapping reference and moves it
  /// to the current q_d once a joint is min(π/4, r/2) or more away from it, r the solver's
  /// seed distance (IkSolver::max_seed_offset; +∞ for an analytic solver). Between two
  /// updates every joint of q_d must move by less than π/2 and less than r/2 (checked: an
  /// update that finds a joint 3π/4 or more, or more than r, from the reference throws).
  double unwrap_period = 1e-3;
  /// The unwrapping reference at t = 0, e.g. the arm's q(0): n entries (the locked joints'
  /// are not used). Empty: the first solution found is used wrapped to (−π, π].
  std::optional<JointVectord> initial_reference;
  /// The joints held fixed (0-based index, value in rad or m): n − 6 of a chain of n > 6
  /// joints, none for a 6-joint chain. The IK and J⁻¹ work on the chain with these joints
  /// rigid (JointLock), whose Jacobian is square; their q_d is the value and their q̇_d,
  /// q̈_d, q⃛_d are zero (docs/manipulator.md, "Redundant arms").
  std::vector<std::pair<int, double>> locked_joints;
  /// The condition number of J above which the conversion fails (docs/model.md §1 inverts J).
  OperationalToJointOptions conversion;
  /// Evaluations recorded by a block with the same chain, IK and options (RecordInto),
  /// looked up before computing: an entry is used only when the whole key matches (time,
  /// inputs, unwrap reference), so the outputs are the same bit for bit with or without
  /// it. The first entry a context finds is recomputed and compared once, and a mismatch
  /// (a table recorded for another arm or other options) is an error naming the block.
  std::shared_ptr<const JointSpaceReferenceTable> precomputed;
};

/// The desired joint motion from the desired tool motion (docs/model.md §1): an IK solver
/// (ik_solver.h; for the paper's arm its geometric IK with a fixed solution number) for
/// q_d, seeded with the unwrap reference, and the operational-to-joint
/// relations for its derivatives,
///   q̇_d = J⁻¹ ẋ_d,   q̈_d = J⁻¹ (ẍ_d − J̇ q̇_d),   q⃛_d = J⁻¹ (x⃛_d − 2 J̇ q̈_d − J̈ q̇_d).
/// For an arm of n > 6 joints, n − 6 are locked (options().locked_joints): IK and J are the
/// reduced 6-joint chain's (reduced_chain()), and the outputs have n entries, the locked
/// joints' at their values with zero rates.
///
///                    ┌─────────────────────────┐
///   position     ──▶ │                         │ ──▶ q_d        (n)
///   rotation     ──▶ │                         │ ──▶ qdot_d     (n)
///   twist        ──▶ │   JointSpaceReference   │ ──▶ qddot_d    (n)
///   acceleration ──▶ │ discrete state: q_ref   │ ──▶ qdddot_d   (n; zero without jerk)
///   jerk         ──▶ │  (with_jerk only)       │
///                    └─────────────────────────┘
///          (every output depends directly on the inputs)
///
/// Inputs are the outputs of trajectories::OperationalTrajectorySource: position (3, m),
/// rotation (9, column-major), twist [ṗ; ω] (6), acceleration (6), jerk (6).
///
/// Branch continuity: IK returns angles in (−π, π]; each joint of q_d is the 2π branch of
/// the tracked solution nearest the reference q_ref, a discrete state that a periodic
/// update (every `unwrap_period`) moves to the current q_d when a joint has gone
/// min(π/4, r/2) from it, r = ik_solver().max_seed_offset() (an update that moves nothing
/// leaves the integrator's history intact, and moving it leaves q_d unchanged). The outputs
/// are thus a function of (t, inputs, discrete state) only, not of the order in which an
/// integrator evaluates trial times. Discrete state: [has_reference (0/1), q_ref (6, the
/// free joints)].
///
/// IK branch: q_ref is also the solver's seed. A numeric solver declares r, the distance
/// ‖q − seed‖∞ within which its solution is the seed's IK branch; an analytic one ignores
/// the seed (r = +∞). An evaluation whose q_d has a joint farther than r from q_ref fails
/// rather than serving a solution that may be another branch (the elbow flipped), and an
/// update that finds one fails naming the period: moving q_ref at r/2 keeps the seed within
/// r of q_d while no joint moves by r/2 within one period.
///
/// Failures are rled::SimulationError with the time, the cause and the block path: the
/// tracked solution does not exist (IkResult::reason(): unreachable, or the wrist centre on
/// the base axis), the wrist is singular, J is too ill-conditioned (its condition number),
/// or q_d is farther from the seed than the solver handles (the joint, q_d and the seed).
///
/// The results for one (t, inputs, q_ref) are kept in a per-context record, so the four
/// outputs cost one IK and one conversion; the record also holds the solver's scratch
/// (IkSolver::MakeScratch, made with the context; a new context makes its own), so
/// nothing is allocated per evaluation. With
/// caching disabled (Context::DisableCaching) neither the record nor options().precomputed
/// serves a value: every evaluation computes. Runs that
/// track the same desired motion can share a JointSpaceReferenceTable of the evaluations
/// at the log times (options().precomputed; filled with RecordInto).
class JointSpaceReference final : public LeafSystem {
 public:
  /// `chain` (n ≥ 6 joints, n − 6 of them in options.locked_joints) and `ik` (for the
  /// chain with those joints locked) describe the same arm (e.g. paper_arm::MakeChain() and
  /// paper_arm::MakeInverseKinematics()), tracking options.solution_number. Throws
  /// std::invalid_argument naming the block (and the joint, for a bad lock).
  JointSpaceReference(std::string name, Chain chain, GeometricInverseKinematics ik,
                      JointSpaceReferenceOptions options = {});
  /// The same with any solver for the reduced chain (`chain` with options.locked_joints
  /// rigid, LockJoints; `chain` itself when none is locked): its num_joints() must be 6.
  /// The options' solution_number is the solver's business then, and is not used.
  JointSpaceReference(std::string name, Chain chain, std::shared_ptr<const IkSolver> ik,
                      JointSpaceReferenceOptions options = {});

  const IkSolver& ik_solver() const { return *ik_; }

  const JointSpaceReferenceOptions& options() const { return options_; }
  /// The arm's chain (n joints) and the chain IK and J⁻¹ work on (6 joints: `chain` with
  /// the locked joints rigid, or `chain` itself).
  const Chain& chain() const { return chain_; }
  const Chain& reduced_chain() const { return reduced_; }

  /// From now on, every evaluation this block computes in `context` (its own context) at
  /// a time on `table`'s grid is also stored in `table`, which must outlive the context's
  /// use (nullptr stops). The context's evaluations stay what they were.
  void RecordInto(Context* context, JointSpaceReferenceTable* table) const;
  /// How many evaluations in `context` (this block's) were taken from options().precomputed.
  long num_precomputed_hits(const Context& context) const;

  static constexpr int kPositionInput = 0, kRotationInput = 1, kTwistInput = 2, kAccelerationInput = 3,
                       kJerkInput = 4;
  static constexpr int kQOutput = 0, kQdotOutput = 1, kQddotOutput = 2, kQdddotOutput = 3;

 private:
  struct Cache;
  void CalcQ(const Context& context, Eigen::Ref<Eigen::VectorXd> y) const;
  void CalcQdot(const Context& context, Eigen::Ref<Eigen::VectorXd> y) const;
  void CalcQddot(const Context& context, Eigen::Ref<Eigen::VectorXd> y) const;
  void CalcQdddot(const Context& context, Eigen::Ref<Eigen::VectorXd> y) const;
  // A rate of the reduced chain as the n-entry output (the locked joints' zero).
  void ExpandRate(const Vector6d& rate, Eigen::Ref<Eigen::VectorXd> y) const;
  void UpdateReference(const Context& context, Eigen::Ref<Eigen::VectorXd> next) const;
  // The evaluation, failing if q_d is farther from the seed than the solver handles
  // (CheckSeedOffset); EvaluateUnchecked is the same without that check.
  const Cache& Evaluate(const Context& context) const;
  const Cache& EvaluateUnchecked(const Context& context) const;
  void CheckSeedOffset(const Context& context, const Cache& cache) const;
  // The 1-based joint number in the arm's chain of a reduced-chain joint (0-based).
  int JointNumber(int free_index) const;
  // Whether a kept evaluation (the record, options().precomputed) may be served: the
  // context's caching switch, the one check of this block's memos.
  static bool MayReuse(const Context& context) { return context.is_caching_enabled(); }
  [[noreturn]] void Fail(const Context& context, const std::string& cause) const;

  Chain chain_;
  std::optional<JointLock> lock_;  ///< set when joints are locked
  Chain reduced_;
  std::shared_ptr<const IkSolver> ik_;
  JointSpaceReferenceOptions options_;
  double seed_radius_ = 0;  ///< ik_->max_seed_offset(): +∞ for a solver that ignores the seed
  double move_offset_ = 0;  ///< the reference moves once a joint is this far: min(π/4, seed_radius_/2)
  int cache_record_ = -1;
};

}  // namespace rled::manipulator
