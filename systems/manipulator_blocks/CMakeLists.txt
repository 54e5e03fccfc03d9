# Blocks over the arm's mathematics (issue 4): the rigid-body plant and the
# operational-to-joint-space reference, thin LeafSystems over rled::manipulator.
rled_add_library(manipulator_blocks
  SOURCES
    arm_dynamics.cc
    joint_space_reference.cc
    joint_space_reference_table.cc
  PUBLIC_LIBS rled::framework rled::manipulator)
