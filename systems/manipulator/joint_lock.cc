#include "rled/systems/manipulator/joint_lock.h"

#include <algorithm>
#include <cmath>
#include <charconv>
#include <string>
#include <stdexcept>

#include <Eigen/Geometry>

namespace rled::manipulator {
namespace {

// The shortest text that reads back as `value`.
std::string Format(double value) {
  char text[32];
  const auto end = std::to_chars(text, text + sizeof(text), value).ptr;
  return std::string(text, end);
}

// Checks the list against `chain` and returns it sorted by index.
std::vector<std::pair<int, double>> CheckedLocks(const Chain& chain, std::vector<std::pair<int, double>> locks) {
  const int n = chain.num_joints();
  const std::string who = "JointLock: chain '" + chain.name() + "'";
  std::vector<bool> seen(static_cast<size_t>(n), false);
  for (const auto& [i, value] : locks) {
    if (i < 0 || i >= n) {
      throw std::invalid_argument(who + ": joint index " + std::to_string(i) + " (0-based) is outside 0.." +
                                  std::to_string(n - 1));
    }
    const std::string label = "JointLock: " + chain.JointLabel(i);
    if (seen[static_cast<size_t>(i)]) throw std::invalid_argument(label + ": locked twice");
    seen[static_cast<size_t>(i)] = true;
    const Joint& joint = chain.joint(i);
    if (!std::isfinite(value)) throw std::invalid_argument(label + ": the locked value " + Format(value) + " is not finite");
    if (value < joint.lower_limit || value > joint.upper_limit) {
      throw std::invalid_argument(label + ": the locked value " + Format(value) + " is outside the joint's limits [" +
                                  Format(joint.lower_limit) + ", " + Format(joint.upper_limit) + "]");
    }
  }
  if (static_cast<int>(locks.size()) >= n) {
    throw std::invalid_argument(who + ": locking " + std::to_string(locks.size()) + " of its " + std::to_string(n) +
                                " joints leaves none free");
  }
  std::sort(locks.begin(), locks.end());
  return locks;
}

// The mass properties of two bodies as one, in body a's frame; b's are in frame X_ab
// (b's frame in a's). Parallel axis theorem about the common centre of mass.
LinkInertia Merge(const LinkInertia& a, const LinkInertia& b, const Eigen::Isometry3d& X_ab) {
  const double mass = a.mass + b.mass;
  const Eigen::Vector3d com_b = X_ab * b.center_of_mass;
  LinkInertia out;
  out.mass = mass;
  out.center_of_mass = mass > 0.0 ? ((a.mass * a.center_of_mass + b.mass * com_b) / mass).eval() : a.center_of_mass;
  auto shift = [&](double m, const Eigen::Vector3d& c) {
    const Eigen::Vector3d d = c - out.center_of_mass;
    return (m * (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose())).eval();
  };
  const Eigen::Matrix3d& R = X_ab.linear();
  out.inertia_about_com = a.inertia_about_com + shift(a.mass, a.center_of_mass) +
                          R * b.inertia_about_com * R.transpose() + shift(b.mass, com_b);
  out.inertia_about_com = (0.5 * (out.inertia_about_com + out.inertia_about_com.transpose())).eval();
  return out;
}

// The joint's motion at coordinate `value`: a rotation about its axis or a slide along it.
Eigen::Isometry3d JointMotion(const Joint& joint, double value) {
  Eigen::Isometry3d motion = Eigen::Isometry3d::Identity();
  if (joint.type == JointType::kPrismatic) {
    motion.translation() = value * joint.axis;
  } else {
    motion.linear() = Eigen::AngleAxisd(value, joint.axis).toRotationMatrix();
  }
  return motion;
}

Chain ReducedChain(const Chain& chain, const std::vector<std::pair<int, double>>& locks) {
  std::vector<bool> locked(static_cast<size_t>(chain.num_joints()), false);
  std::vector<double> value(static_cast<size_t>(chain.num_joints()), 0.0);
  for (const auto& [i, v] : locks) {
    locked[static_cast<size_t>(i)] = true;
    value[static_cast<size_t>(i)] = v;
  }
  std::vector<Segment> segments;
  // The frame of the last locked link in the last kept link's frame (the base frame
  // before the first kept joint): what the next kept joint's placement and the tool hang from.
  Eigen::Isometry3d pending = Eigen::Isometry3d::Identity();
  for (int i = 0; i < chain.num_joints(); ++i) {
    const Segment& segment = chain.segments()[static_cast<size_t>(i)];
    if (!locked[static_cast<size_t>(i)]) {
      Segment kept = segment;
      kept.joint.placement = pending * segment.joint.placement;
      segments.push_back(std::move(kept));
      pending = Eigen::Isometry3d::Identity();
      continue;
    }
    const Eigen::Isometry3d link_frame =
        pending * segment.joint.placement * JointMotion(segment.joint, value[static_cast<size_t>(i)]) *
        segment.link.frame_in_joint;
    // A link locked before any free joint is part of the base: it never moves.
    if (!segments.empty()) {
      segments.back().link.inertia = Merge(segments.back().link.inertia, segment.link.inertia, link_frame);
    }
    pending = link_frame;
  }
  // Named after its locks: messages about the reduced chain number its joints 1..6, which
  // are not the full chain's numbers ("joint 3 'panda_joint4' of chain 'panda with
  // panda_joint3 locked'").
  std::string name = chain.name() + " with ";
  bool first = true;
  for (int i = 0; i < chain.num_joints(); ++i) {
    if (!locked[static_cast<size_t>(i)]) continue;
    name += (first ? "" : ", ") + chain.joint(i).name;
    first = false;
  }
  name += " locked";
  return Chain(std::move(name), std::move(segments), pending * chain.tool_in_last_link(), chain.gravity());
}

}  // namespace

JointLock::JointLock(const Chain& chain, std::vector<std::pair<int, double>> joints_and_values)
    : num_joints_(chain.num_joints()),
      locked_(CheckedLocks(chain, std::move(joints_and_values))),
      reduced_(ReducedChain(chain, locked_)) {
  size_t k = 0;
  for (int i = 0; i < num_joints_; ++i) {
    if (k < locked_.size() && locked_[k].first == i) {
      ++k;
    } else {
      free_.push_back(i);
    }
  }
}

JointVectord JointLock::ExpandPosition(const JointVectord& q_free) const {
  JointVectord q = ExpandRate(q_free);
  for (const auto& [i, value] : locked_) q[i] = value;
  return q;
}

JointVectord JointLock::ExpandRate(const JointVectord& rate_free) const {
  if (rate_free.size() != static_cast<Eigen::Index>(free_.size())) {
    throw std::invalid_argument("JointLock: chain '" + reduced_.name() + "': a reduced joint vector has " +
                                std::to_string(rate_free.size()) + " entries, the reduced chain " +
                                std::to_string(free_.size()) + " joints");
  }
  JointVectord full = JointVectord::Zero(num_joints_);
  for (size_t k = 0; k < free_.size(); ++k) full[free_[k]] = rate_free[static_cast<Eigen::Index>(k)];
  return full;
}

JointVectord JointLock::Reduce(const JointVectord& full) const {
  if (full.size() != num_joints_) {
    throw std::invalid_argument("JointLock: chain '" + reduced_.name() + "': a full joint vector has " +
                                std::to_string(full.size()) + " entries, the chain " + std::to_string(num_joints_) +
                                " joints");
  }
  JointVectord out(static_cast<Eigen::Index>(free_.size()));
  for (size_t k = 0; k < free_.size(); ++k) out[static_cast<Eigen::Index>(k)] = full[free_[k]];
  return out;
}

Chain LockJoints(const Chain& chain, const std::vector<std::pair<int, double>>& joints_and_values) {
  return JointLock(chain, joints_and_values).reduced_chain();
}

}  // namespace rled::manipulator
