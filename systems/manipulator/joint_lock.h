#pragma once
/// Joints held fixed: the chain with some joints made rigid at given values, and the maps
/// between its coordinates and the full chain's (docs/manipulator.md, "Redundant arms").
///
/// A redundant arm (n > 6) tracks an operational path through the IK block once n − 6 of its
/// joints are locked: the reduced chain has a square Jacobian, so the block's exact
/// relations q̇_d = J_r⁻¹ ẋ_d etc. (docs/model.md §1) hold on it, and the locked joints' q_d
/// stay at their values with q̇_d = q̈_d = q⃛_d = 0. Locking joint i at value v is the full
/// chain restricted to q_i = v, q̇_i = 0: the reduced chain's FK and J at q_free are the full
/// chain's at the inserted q (J: the free columns), and its M and g are the full M's
/// free-joint submatrix and the free entries of g (the locked link moves rigidly with the
/// link before it; the locked joint's rotor and friction do not move).

#include <utility>
#include <vector>

#include "rled/systems/manipulator/chain.h"
#include "rled/systems/manipulator/types.h"

namespace rled::manipulator {

/// A chain with some joints locked, and the index maps between the two coordinate sets.
class JointLock {
 public:
  /// Locks joints (0-based index, value in rad or m) of `chain`. Throws std::invalid_argument
  /// naming the chain, or the joint (its index and name), and the value at fault: an index
  /// outside 0..n−1, a joint given twice, a value that is not finite or is outside the
  /// joint's limits, or every joint locked.
  JointLock(const Chain& chain, std::vector<std::pair<int, double>> joints_and_values);

  /// The full chain's number of joints n.
  int num_joints() const { return num_joints_; }
  /// The chain with the locked joints rigid: n − (number locked) joints, the free ones in
  /// their order; each locked link merged into the link before it (the base: dropped),
  /// the joint after it placed through it, and the tool placed through a locked last link.
  /// Named "<chain> with <locked joints> locked", since its joint numbers are not the full
  /// chain's.
  const Chain& reduced_chain() const { return reduced_; }
  /// The locked joints (index, value), sorted by index.
  const std::vector<std::pair<int, double>>& locked() const { return locked_; }
  /// The full chain's index of each reduced-chain joint, increasing.
  const std::vector<int>& free_joints() const { return free_; }

  /// The full q (n entries) of the reduced chain's q_free: the locked joints at their values.
  JointVectord ExpandPosition(const JointVectord& q_free) const;
  /// The full q̇ (or q̈, q⃛) of the reduced chain's: the locked joints' entries zero.
  JointVectord ExpandRate(const JointVectord& rate_free) const;
  /// The reduced chain's entries of a full joint vector (the locked entries dropped).
  JointVectord Reduce(const JointVectord& full) const;

 private:
  int num_joints_;
  std::vector<std::pair<int, double>> locked_;
  std::vector<int> free_;
  Chain reduced_;
};

/// JointLock(chain, joints_and_values).reduced_chain(): `chain` with those joints rigid.
Chain LockJoints(const Chain& chain, const std::vector<std::pair<int, double>>& joints_and_values);

}  // namespace rled::manipulator
