#include "rled/systems/manipulator/joint_space_reference.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <utility>

#include "rled/framework/error.h"
#include "rled/framework/same_values.h"
#include "rled/systems/manipulator/workspace.h"

namespace rled::manipulator {

// What one evaluation computed, and for which (t, inputs, discrete state).
struct JointSpaceReference::Cache {
  using Key = JointSpaceReferenceTable::Key;
  Cache(const Chain& chain, std::shared_ptr<const IkSolver> ik) : ws(chain), ik_scratch(std::move(ik)) {}
  bool valid = false;
  Key key = Key::Zero();
  Workspace<double> ws;
  // The solver's scratch for this context. Each context's record is a copy of the block's
  // initial one (DeclareRecord), and a copied IkScratch makes a fresh scratch, so no two
  // contexts share one.
  IkScratch ik_scratch;
  Vector6d q = Vector6d::Zero();
  JointVectord seed = JointVectord::Zero(6);
  JointVectord solution = JointVectord::Zero(6);
  JointSpaceMotion motion;
  JointSpaceReferenceTable* recording = nullptr;  ///< RecordInto's table
  bool precomputed_checked = false;               ///< the first precomputed entry was verified
  long precomputed_hits = 0;
};

namespace {
std::shared_ptr<const IkSolver> TrackSolution(GeometricInverseKinematics ik, int number, const std::string& name) {
  if (number < 1 || number > 8) {
    throw std::invalid_argument("JointSpaceReference '" + name + "': solution_number must be 1..8, got " +
                                std::to_string(number));
  }
  return std::make_shared<AnalyticIkSolver<GeometricInverseKinematics>>(std::move(ik), number,
                                                                        "GeometricInverseKinematics");
}

std::optional<JointLock> MakeLock(const Chain& chain, const JointSpaceReferenceOptions& options,
                                  const std::string& name) {
  if (options.locked_joints.empty()) return std::nullopt;
  try {
    return JointLock(chain, options.locked_joints);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument("JointSpaceReference '" + name + "': locked_joints: " + e.what());
  }
}
}  // namespace

JointSpaceReference::JointSpaceReference(std::string name, Chain chain, GeometricInverseKinematics ik,
                                         JointSpaceReferenceOptions options)
    : JointSpaceReference(name, std::move(chain), TrackSolution(std::move(ik), options.solution_number, name),
                          options) {}

JointSpaceReference::JointSpaceReference(std::string name, Chain chain, std::shared_ptr<const IkSolver> ik,
                                         JointSpaceReferenceOptions options)
    : LeafSystem(std::move(name)),
      chain_(std::move(chain)),
      lock_(MakeLock(chain_, options, get_name())),
      reduced_(lock_ ? lock_->reduced_chain() : chain_),
      ik_(std::move(ik)),
      options_(std::move(options)) {
  const std::string who = "JointSpaceReference '" + get_name() + "'";
  const int n = chain_.num_joints();
  if (reduced_.num_joints() != 6) {
    throw std::invalid_argument(who + ": chain '" + chain_.name() + "' has " + std::to_string(n) + " joints and " +
                                std::to_string(options_.locked_joints.size()) +
                                " locked; J⁻¹ of docs/model.md §1 needs 6 free joints" +
                                (n > 6 ? ": lock " + std::to_string(n - 6) + " (options().locked_joints)" : ""));
  }
  if (!ik_) throw std::invalid_argument(who + ": the IK solver is null");
  if (ik_->num_joints() != reduced_.num_joints()) {
    throw std::invalid_argument(who + ": the IK solver (" + ik_->Describe() + ") has " +
                                std::to_string(ik_->num_joints()) + " joints, the " +
                                (lock_ ? "reduced chain " : "chain ") + std::to_string(reduced_.num_joints()));
  }
  seed_radius_ = ik_->max_seed_offset();
  if (!(seed_radius_ > 0)) {
    throw std::invalid_argument(who + ": the IK solver (" + ik_->Describe() +
                                ") declares a seed distance (max_seed_offset) that is not positive: " +
                                std::to_string(seed_radius_));
  }
  move_offset_ = std::min(std::numbers::pi / 4, seed_radius_ / 2);
  if (!(options_.unwrap_period > 0) || !std::isfinite(options_.unwrap_period)) {
    throw std::invalid_argument(who + ": unwrap_period must be positive and finite, got " +
                                std::to_string(options_.unwrap_period));
  }
  if (options_.initial_reference && options_.initial_reference->size() != n) {
    throw std::invalid_argument(who + ": initial_reference has " + std::to_string(options_.initial_reference->size()) +
                                " entries, the chain " + std::to_string(n) + " joints");
  }
  if (options_.initial_reference && !options_.initial_reference->allFinite()) {
    throw std::invalid_argument(who + ": initial_reference is not finite");
  }
  DeclareInputPort("position", 3);
  DeclareInputPort("rotation", 9);
  DeclareInputPort("twist", 6);
  DeclareInputPort("acceleration", 6);
  if (options_.with_jerk) DeclareInputPort("jerk", 6);
  DeclareOutputPort("q_d", n, &JointSpaceReference::CalcQ);
  DeclareOutputPort("qdot_d", n, &JointSpaceReference::CalcQdot);
  DeclareOutputPort("qddot_d", n, &JointSpaceReference::CalcQddot);
  DeclareOutputPort("qdddot_d", n, &JointSpaceReference::CalcQdddot);
  Eigen::VectorXd reference = Eigen::VectorXd::Zero(7);
  if (options_.initial_reference) {
    reference[0] = 1.0;
    reference.tail(6) = lock_ ? lock_->Reduce(*options_.initial_reference) : *options_.initial_reference;
  }
  DeclareDiscreteState(reference);
  DeclarePeriodicDiscreteUpdate(options_.unwrap_period, 0.0, &JointSpaceReference::UpdateReference);
  cache_record_ = DeclareRecord(Cache(reduced_, ik_));
}

void JointSpaceReference::Fail(const Context& context, const std::string& cause) const {
  std::ostringstream message;
  message << "JointSpaceReference '" << GetPath() << "' at t = " << context.get_time() << " s: " << cause;
  throw SimulationError(message.str(), context.get_time(), GetPath());
}

const JointSpaceReference::Cache& JointSpaceReference::Evaluate(const Context& context) const {
  const Cache& cache = EvaluateUnchecked(context);
  if (std::isfinite(seed_radius_)) CheckSeedOffset(context, cache);
  return cache;
}

void JointSpaceReference::CheckSeedOffset(const Context& context, const Cache& cache) const {
  // The seed is the reference (when there is one): a solution beyond the distance the
  // solver handles from its seed may be on another IK branch, and is not served.
  const auto reference = context.get_discrete_state();
  if (reference[0] == 0.0) return;
  int farthest = 0;
  for (int j = 1; j < 6; ++j) {
    if (std::abs(cache.q[j] - reference[1 + j]) > std::abs(cache.q[farthest] - reference[1 + farthest])) farthest = j;
  }
  const double offset = std::abs(cache.q[farthest] - reference[1 + farthest]);
  if (offset <= seed_radius_) return;
  std::ostringstream cause;
  cause << "the numeric IK reached a solution " << offset << " rad from its seed at joint " << JointNumber(farthest)
        << " (q_d = " << cache.q[farthest] << " rad, seed = unwrap reference = " << reference[1 + farthest]
        << " rad), beyond the " << seed_radius_ << " rad its solver (" << ik_->Describe()
        << ") handles: another IK branch, or a path faster than the unwrap period of " << options_.unwrap_period
        << " s allows: shorten unwrap_period (a scenario's ik.unwrap_period_s)";
  Fail(context, cause.str());
}

int JointSpaceReference::JointNumber(int free_index) const {
  return 1 + (lock_ ? lock_->free_joints()[static_cast<size_t>(free_index)] : free_index);
}

const JointSpaceReference::Cache& JointSpaceReference::EvaluateUnchecked(const Context& context) const {
  Cache& cache = context.get_mutable_record<Cache>(cache_record_);
  const Eigen::VectorXd& position = get_input_port(kPositionInput).Eval(context);
  const Eigen::VectorXd& rotation = get_input_port(kRotationInput).Eval(context);
  const Eigen::VectorXd& twist = get_input_port(kTwistInput).Eval(context);
  const Eigen::VectorXd& acceleration = get_input_port(kAccelerationInput).Eval(context);
  const Eigen::VectorXd* jerk = options_.with_jerk ? &get_input_port(kJerkInput).Eval(context) : nullptr;
  const auto reference = context.get_discrete_state();
  using K = JointSpaceReferenceTable;
  // The record is reused when (t, inputs, reference) are those it holds; compared in place,
  // the time first (a new time is the usual miss).
  const double* held = cache.key.data();
  const bool may_reuse = MayReuse(context);
  if (may_reuse && cache.valid && held[K::kTime] == context.get_time() && SameValues(held + K::kPosition, position.data(), 3) &&
      SameValues(held + K::kRotation, rotation.data(), 9) && SameValues(held + K::kTwist, twist.data(), 6) &&
      SameValues(held + K::kAcceleration, acceleration.data(), 6) &&
      (jerk == nullptr || SameValues(held + K::kJerk, jerk->data(), 6)) &&
      SameValues(held + K::kReference, reference.data(), 7)) {
    return cache;
  }
  Cache::Key key;
  key[K::kTime] = context.get_time();
  key.segment<3>(K::kPosition) = position;
  key.segment<9>(K::kRotation) = rotation;
  key.segment<6>(K::kTwist) = twist;
  key.segment<6>(K::kAcceleration) = acceleration;
  if (jerk != nullptr) {
    key.segment<6>(K::kJerk) = *jerk;
  } else {
    key.segment<6>(K::kJerk).setZero();
  }
  key.segment<7>(K::kReference) = reference;
  cache.valid = false;
  const JointSpaceReferenceTable::Entry* precomputed =
      may_reuse && options_.precomputed ? options_.precomputed->Find(key) : nullptr;
  if (precomputed != nullptr && cache.precomputed_checked) {
    cache.q = precomputed->q;
    cache.motion = precomputed->motion;
    cache.key = key;
    cache.valid = true;
    ++cache.precomputed_hits;
    return cache;
  }

  // q_d: the solver's solution (docs/model.md §1: the tracked geometric IK solution for the
  // paper's arm), seeded with the reference, each joint on the 2π branch nearest it.
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = Eigen::Map<const Eigen::Matrix3d>(rotation.data());
  pose.translation() = position;
  if (reference[0] != 0.0) {
    cache.seed = reference.tail(6);
  } else {
    cache.seed.setZero();
  }
  std::string why;
  if (!ik_->Solve(pose, cache.seed, cache.ik_scratch.get(), cache.solution, why)) Fail(context, why);
  const JointVectord& solution = cache.solution;
  if (reference[0] != 0.0) {
    for (int j = 0; j < 6; ++j) cache.q[j] = reference[1 + j] + WrapAngle(solution[j] - reference[1 + j]);
  } else {
    cache.q = solution;
  }

  // q̇_d, q̈_d (and q⃛_d) from J, J̇ (and J̈) at q_d (docs/model.md §1).
  try {
    const Vector6d twist6 = twist;
    const Vector6d acceleration6 = acceleration;
    if (options_.with_jerk) {
      const Vector6d jerk6 = key.segment<6>(K::kJerk);
      cache.motion = OperationalToJointSpace(reduced_, cache.ws, cache.q, twist6, acceleration6, jerk6,
                                             options_.conversion);
    } else {
      cache.motion = OperationalToJointSpace(reduced_, cache.ws, cache.q, twist6, acceleration6, std::nullopt,
                                             options_.conversion);
    }
  } catch (const IllConditionedJacobianError& e) {
    std::ostringstream cause;
    cause << "the Jacobian at q_d is ill-conditioned (condition number " << e.condition_number() << " > "
          << options_.conversion.max_condition_number << "): " << e.what();
    Fail(context, cause.str());
  }
  if (precomputed != nullptr) {
    // The first entry found is checked against the block's own evaluation: the key does
    // not cover the chain, the IK or the options the table was recorded with.
    const bool same = precomputed->q == cache.q && precomputed->motion.velocity == cache.motion.velocity &&
                      precomputed->motion.acceleration == cache.motion.acceleration &&
                      precomputed->motion.jerk == cache.motion.jerk;
    if (!same) {
      Fail(context, "the precomputed desired motion (options().precomputed) differs from this block's own evaluation"
                    " at this time: it was recorded for another chain, IK or options");
    }
    cache.precomputed_checked = true;
  }
  if (cache.recording != nullptr) cache.recording->Record(key, cache.q, cache.motion);
  cache.key = key;
  cache.valid = true;
  return cache;
}

void JointSpaceReference::RecordInto(Context* context, JointSpaceReferenceTable* table) const {
  if (context == nullptr) throw std::invalid_argument("JointSpaceReference '" + get_name() + "': RecordInto: context is null");
  ValidateContext(*context);
  context->get_mutable_record<Cache>(cache_record_).recording = table;
}

long JointSpaceReference::num_precomputed_hits(const Context& context) const {
  ValidateContext(context);
  return context.get_mutable_record<Cache>(cache_record_).precomputed_hits;
}

void JointSpaceReference::CalcQ(const Context& context, Eigen::Ref<Eigen::VectorXd> y) const {
  const Cache& cache = Evaluate(context);
  if (lock_) {
    y = lock_->ExpandPosition(cache.q);
  } else {
    y = cache.q;
  }
}

void JointSpaceReference::ExpandRate(const Vector6d& rate, Eigen::Ref<Eigen::VectorXd> y) const {
  if (lock_) {
    y = lock_->ExpandRate(rate);
  } else {
    y = rate;
  }
}

void JointSpaceReference::CalcQdot(const Context& context, Eigen::Ref<Eigen::VectorXd> y) const {
  ExpandRate(Evaluate(context).motion.velocity, y);
}

void JointSpaceReference::CalcQddot(const Context& context, Eigen::Ref<Eigen::VectorXd> y) const {
  ExpandRate(Evaluate(context).motion.acceleration, y);
}

void JointSpaceReference::CalcQdddot(const Context& context, Eigen::Ref<Eigen::VectorXd> y) const {
  if (options_.with_jerk) {
    ExpandRate(Evaluate(context).motion.jerk, y);
  } else {
    y.setZero();
  }
}

void JointSpaceReference::UpdateReference(const Context& context, Eigen::Ref<Eigen::VectorXd> next) const {
  // Unchecked: a joint beyond the solver's seed distance is this update's error, which
  // says the period is too long for the path.
  const Cache& cache = EvaluateUnchecked(context);
  // The reference stays where it is while every joint of q_d is within move_offset_ of it
  // (π/4, or half the solver's seed distance r if less), so that most updates change
  // nothing and the simulator keeps the integrator's history (Simulator step 1). Moving it
  // never changes q_d: the new reference is q_d itself, on the same 2π branch. Safe while
  // no joint moves by π/2 within one period: from less than π/4 it stays below 3π/4 < π,
  // the point where the 2π branch would flip; and, for a seeded solver, while no joint
  // moves by r/2 within one period: from less than r/2 the seed stays within r of q_d.
  if (next[0] != 0.0) {
    double farthest = 0.0;
    for (int j = 0; j < 6; ++j) {
      const double offset = std::abs(cache.q[j] - next[1 + j]);
      if (offset > seed_radius_) {
        std::ostringstream cause;
        cause << "joint " << JointNumber(j) << " of q_d is " << offset << " rad from its unwrap reference after one"
              << " unwrap period of " << options_.unwrap_period << " s, beyond the " << seed_radius_
              << " rad its IK solver (" << ik_->Describe() << ") handles from its seed (a joint may move by less than "
              << seed_radius_ / 2 << " rad within one period): shorten unwrap_period (a scenario's"
              << " ik.unwrap_period_s)";
        Fail(context, cause.str());
      }
      if (offset >= 3 * std::numbers::pi / 4) {
        std::ostringstream cause;
        cause << "joint " << JointNumber(j) << " of q_d is " << offset << " rad from its unwrap reference after one unwrap"
              << " period of " << options_.unwrap_period << " s (it moved by π/2 or more; at most π/2 is safe):"
              << " shorten unwrap_period";
        Fail(context, cause.str());
      }
      farthest = std::max(farthest, offset);
    }
    if (farthest < move_offset_) return;
  }
  next[0] = 1.0;
  next.tail(6) = cache.q;
}

}  // namespace rled::manipulator
