# The arm's mathematics: plain classes and free functions, no framework dependency.
rled_add_library(manipulator
  SOURCES
    chain.cc
    denavit_hartenberg.cc
    ik_path_tracker.cc
    ik_solver.cc
    inverse_kinematics.cc
    joint_lock.cc
    ipopt_solve_mutex.cc
    levenberg_marquardt_ik.cc
    link_inertia.cc
    numeric_inverse_kinematics.cc
    opw_inverse_kinematics.cc
    operational_space.cc
    paper_arm.cc
    ur_inverse_kinematics.cc
    posture_inverse_kinematics.cc
    random_restart_inverse_kinematics.cc
    tracking_inverse_kinematics.cc
  PUBLIC_LIBS Eigen3::Eigen
  PRIVATE_LIBS PkgConfig::IPOPT)

# The blocks over that mathematics (the rigid-body plant and the operational-to-joint-space
# reference): a second library in the same folder and namespace, so that the mathematics
# itself keeps no framework dependency.
rled_add_library(manipulator_blocks
  SOURCES
    arm_dynamics.cc
    joint_space_reference.cc
    joint_space_reference_table.cc
  PUBLIC_LIBS rled::framework rled::manipulator)
