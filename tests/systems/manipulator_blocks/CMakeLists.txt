# Tests of systems/manipulator_blocks: one file per block. Each links the allocation
# counter (tests/support) to check that evaluations allocate nothing.
foreach(name arm_dynamics_test joint_space_reference_test)
  rled_add_test(${name}
    SOURCES ${name}.cc ${PROJECT_SOURCE_DIR}/tests/support/allocation_counter.cc
    LIBS rled::manipulator_blocks rled::trajectories GTest::gmock)
endforeach()
