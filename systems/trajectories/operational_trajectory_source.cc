#include "rled/systems/trajectories/operational_trajectory_source.h"

#include <utility>

namespace rled::trajectories {

OperationalTrajectorySource::OperationalTrajectorySource(std::string name, OperationalTrajectory trajectory)
    : LeafSystem(std::move(name)), trajectory_(std::move(trajectory)) {
  // A function of time only: no output depends on an input (there are none), so the
  // source never takes part in an algebraic loop.
  DeclareOutputPort("position", 3, &OperationalTrajectorySource::CalcPosition, PortDependencies::StateOnly());
  DeclareOutputPort("rotation", 9, &OperationalTrajectorySource::CalcRotation, PortDependencies::StateOnly());
  DeclareOutputPort("twist", 6, &OperationalTrajectorySource::CalcTwist, PortDependencies::StateOnly());
  DeclareOutputPort("acceleration", 6, &OperationalTrajectorySource::CalcAcceleration,
                    PortDependencies::StateOnly());
  DeclareOutputPort("jerk", 6, &OperationalTrajectorySource::CalcJerk, PortDependencies::StateOnly());
}

void OperationalTrajectorySource::CalcPosition(const Context& context, Eigen::Ref<Eigen::VectorXd> y) const {
  y = trajectory_.Position(context.get_time());
}

void OperationalTrajectorySource::CalcRotation(const Context& context, Eigen::Ref<Eigen::VectorXd> y) const {
  // Column-major, Eigen's default layout: y = [x_d; y_d; z_d], the tool axes.
  Eigen::Map<Eigen::Matrix3d>(y.data()) = trajectory_.Rotation(context.get_time());
}

void OperationalTrajectorySource::CalcTwist(const Context& context, Eigen::Ref<Eigen::VectorXd> y) const {
  y = trajectory_.Twist(context.get_time());
}

void OperationalTrajectorySource::CalcAcceleration(const Context& context, Eigen::Ref<Eigen::VectorXd> y) const {
  y = trajectory_.Acceleration(context.get_time());
}

void OperationalTrajectorySource::CalcJerk(const Context& context, Eigen::Ref<Eigen::VectorXd> y) const {
  y = trajectory_.Jerk(context.get_time());
}

}  // namespace rled::trajectories
