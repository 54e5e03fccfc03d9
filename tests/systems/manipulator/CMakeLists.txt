# Tests of systems/manipulator: one file per class or algorithm.
find_package(orocos_kdl REQUIRED CONFIG)

function(rled_add_manipulator_test name)
  rled_add_test(${name} SOURCES ${name}.cc LIBS rled::manipulator ${ARGN})
endfunction()

rled_add_manipulator_test(chain_test)
rled_add_manipulator_test(joint_lock_test)
rled_add_manipulator_test(sin_cos_test)
rled_add_manipulator_test(paper_arm_test)
rled_add_manipulator_test(forward_kinematics_test)
rled_add_manipulator_test(jacobian_test)
rled_add_manipulator_test(jacobian_derivatives_test)
rled_add_manipulator_test(operational_space_test)
rled_add_manipulator_test(rnea_test)
rled_add_manipulator_test(crba_test)
rled_add_manipulator_test(mass_matrix_product_test)
rled_add_manipulator_test(coriolis_test)
rled_add_manipulator_test(forward_dynamics_test)
rled_add_manipulator_test(autodiff_test)
rled_add_manipulator_test(inverse_kinematics_test)
rled_add_manipulator_test(ik_path_tracker_test)
rled_add_manipulator_test(numeric_inverse_kinematics_test)
rled_add_test(opw_inverse_kinematics_test
  SOURCES opw_inverse_kinematics_test.cc ${PROJECT_SOURCE_DIR}/tests/support/allocation_counter.cc
  LIBS rled::manipulator GTest::gmock)
rled_add_test(ur_inverse_kinematics_test
  SOURCES ur_inverse_kinematics_test.cc ${PROJECT_SOURCE_DIR}/tests/support/allocation_counter.cc
  LIBS rled::manipulator GTest::gmock)
rled_add_manipulator_test(tracking_inverse_kinematics_test)
rled_add_manipulator_test(random_restart_inverse_kinematics_test)
rled_add_manipulator_test(posture_inverse_kinematics_test)
rled_add_test(manipulator_allocation_test
  SOURCES manipulator_allocation_test.cc ${PROJECT_SOURCE_DIR}/tests/support/allocation_counter.cc
  LIBS rled::manipulator)
rled_add_test(numeric_ik_allocation_test
  SOURCES numeric_ik_allocation_test.cc ${PROJECT_SOURCE_DIR}/tests/support/allocation_counter.cc
  LIBS rled::manipulator)

# Orocos KDL is a test-only dependency (BUILD-NOTES.md): no imported target.
rled_add_manipulator_test(kdl_comparison_test ${orocos_kdl_LIBRARIES})
target_include_directories(kdl_comparison_test PRIVATE ${orocos_kdl_INCLUDE_DIRS})
# Debian's liborocos-kdl is built without AddressSanitizer, so Eigen inside it takes
# glibc's malloc as 16-byte aligned and frees with std::free. Under ASan Eigen stops
# assuming that (__SANITIZE_ADDRESS__) and frees with its own offset scheme, so KDL
# objects built in the library and destroyed by inline destructors here (e.g.
# ChainFdSolver_RNE) are freed the wrong way. ASan's malloc is 16-byte aligned too:
# keep Eigen's assumption, as the library does (no effect outside ASan builds).
target_compile_definitions(kdl_comparison_test PRIVATE EIGEN_MALLOC_ALREADY_ALIGNED=1)

# The blocks (rled::manipulator_blocks). Each links the allocation counter (tests/support)
# to check that evaluations allocate nothing.
foreach(name arm_dynamics_test joint_space_reference_test)
  rled_add_test(${name}
    SOURCES ${name}.cc ${PROJECT_SOURCE_DIR}/tests/support/allocation_counter.cc
    LIBS rled::manipulator_blocks rled::trajectories GTest::gmock)
endforeach()
# The IK block with the numeric solver runs on a URDF arm (tests/diagrams/data).
target_link_libraries(joint_space_reference_test PRIVATE rled::parsers)
target_compile_definitions(joint_space_reference_test PRIVATE RLED_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# The IK block's solvers on a URDF arm of no closed-form class (tests/diagrams/data).
rled_add_test(ik_solver_test
  SOURCES ik_solver_test.cc ${PROJECT_SOURCE_DIR}/tests/support/allocation_counter.cc
  LIBS rled::manipulator rled::parsers GTest::gmock)
target_compile_definitions(ik_solver_test PRIVATE RLED_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
