# The manipulator benchmark: rled against Orocos KDL on the paper's arm.
# Included by tests/benchmarks/CMakeLists.txt with include(manipulator.cmake OPTIONAL).
# KDL has no imported target; never build it with -march=native.
find_package(orocos_kdl REQUIRED CONFIG)
rled_add_benchmark(manipulator_benchmark
  SOURCES ${CMAKE_CURRENT_LIST_DIR}/manipulator_benchmark.cc
  LIBS rled::manipulator ${orocos_kdl_LIBRARIES}
  EXPECT
    # Each timed pair computes the same outputs (m, rad, N·m, rad/s² alike).
    "BM_Kdl_(ForwardKinematics|Jacobian|JacobianDot|MassMatrix|Rnea|ForwardDynamics)$:max_abs_diff_vs_rled<1e-9"
    # rled's numeric IK converges from a warm start 0.1 rad away.
    "BM_Rled_NumericInverseKinematics$:failure_rate==0")
target_include_directories(manipulator_benchmark PRIVATE ${orocos_kdl_INCLUDE_DIRS})

# rled against KDL on every shipped arm, both read from the same URDF (KDL through
# kdl_parser, as tests/systems/parsers/kdl_cross_check_test): each pair agrees before it is
# timed (the benchmark fails otherwise), and rled is at least 3x faster on every call and arm,
# both timed in alternating blocks of the same states in the same run.
find_package(urdfdom REQUIRED CONFIG)
find_library(RLED_KDL_PARSER_LIBRARY kdl_parser REQUIRED)
set(robot_files_calls ToolPose Jacobian JacobianDot MassMatrix Rnea Gravity ForwardDynamics)
set(robot_files_expectations "")
foreach(call IN LISTS robot_files_calls)
  list(APPEND robot_files_expectations "BM_${call}/:max_abs_diff_vs_rled<1e-9")
  list(APPEND robot_files_expectations "BM_${call}/:kdl_over_rled>=3")
endforeach()
rled_add_benchmark(robot_files_benchmark
  SOURCES ${CMAKE_CURRENT_LIST_DIR}/robot_files_benchmark.cc
  LIBS rled::parsers ${orocos_kdl_LIBRARIES} ${RLED_KDL_PARSER_LIBRARY} urdfdom::urdfdom_model
  EXPECT ${robot_files_expectations})
target_include_directories(robot_files_benchmark PRIVATE ${orocos_kdl_INCLUDE_DIRS})
target_compile_definitions(robot_files_benchmark PRIVATE RLED_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                           EIGEN_MALLOC_ALREADY_ALIGNED=1)

# The analytic IK of the OPW test arms (tests/systems/manipulator/test_arms.h), against the
# geometric method and KDL's LMA in the same run. The bounds: the solutions reproduce their
# poses and agree with the geometric method; the time is within 3× of the geometric
# method's (the same work: 8 solutions) and far below KDL's LMA (one solution), bounds
# that a 10× slowdown breaks.
rled_add_benchmark(analytic_ik_benchmark
  SOURCES ${CMAKE_CURRENT_LIST_DIR}/analytic_ik_benchmark.cc
  LIBS rled::manipulator ${orocos_kdl_LIBRARIES}
  EXPECT
    "BM_Opw_Solve/:max_pose_error<1e-10"
    "BM_Opw_Solve/:generating_q_missing==0"
    "BM_Opw_Solve/paper$:max_diff_vs_geometric<1e-9"
    "BM_Opw_Solve/paper$:vs_geometric<3"
    "BM_Opw_Solve/:kdl_lma_over_opw>10")
target_include_directories(analytic_ik_benchmark PRIVATE ${orocos_kdl_INCLUDE_DIRS})

# The UR-class analytic IK against KDL's LMA on UR5, UR10, UR5e and the URDF UR5. The smoke
# run checks that every solution reproduces its pose and that the generating q is found, and
# that all 8 solutions stay more than 10x faster than one LMA solve (a 10x regression fails).
rled_add_benchmark(ur_ik_benchmark
  SOURCES ${CMAKE_CURRENT_LIST_DIR}/ur_ik_benchmark.cc
  LIBS rled::manipulator ${orocos_kdl_LIBRARIES}
  EXPECT
    "BM_Rled_UrIkAll/:max_pose_error<1e-10"
    "BM_Rled_UrIkAll/:generating_q_found==1"
    "BM_Rled_UrIkAll/:vs_kdl_lma>10")
target_include_directories(ur_ik_benchmark PRIVATE ${orocos_kdl_INCLUDE_DIRS}
                           ${PROJECT_SOURCE_DIR}/tests/systems/manipulator)

# Numeric IK for any chain (tracking and from scratch) against KDL's LMA and NR_JL. The
# smoke run solves 200 random poses per arm instead of 1,000.
rled_add_benchmark(numeric_ik_benchmark
  SOURCES ${CMAKE_CURRENT_LIST_DIR}/numeric_ik_benchmark.cc
  LIBS rled::manipulator ${orocos_kdl_LIBRARIES}
  EXPECT
    # A tracking call, 1 ms of motion from the last solution, converges to 1e-9 within 5 us
    # (the fastest block of 64 calls: the mean of a run of milliseconds on a shared machine
    # carries its interference).
    "BM_Rled_Tracking/:failure_rate==0"
    "BM_Rled_Tracking/:max_position_error_m<1e-9"
    "BM_Rled_Tracking/:us_per_call_best_block<5"
    # From scratch, TRAC-IK's benchmark (target >= 99.5 %, measured on 10,000 poses by
    # run_benchmarks.py): in the smoke run's 200 poses at most 2 miss the 5 ms wall-clock
    # timeout, which a loaded machine shortens.
    "BM_FromScratch/:success_rate>=0.99"
    "BM_FromScratch/:max_position_error_m<1e-5"
    # Its median time against KDL's in the same run, on the same poses.
    "BM_FromScratch/:vs_kdl_lma>2"
    "BM_FromScratch/:vs_kdl_nrjl>2")
target_include_directories(numeric_ik_benchmark PRIVATE ${orocos_kdl_INCLUDE_DIRS})
target_compile_definitions(numeric_ik_benchmark PRIVATE EIGEN_MALLOC_ALREADY_ALIGNED=1)
set_tests_properties(numeric_ik_benchmark.smoke PROPERTIES ENVIRONMENT "RLED_IK_POSES=200")

# One solve of the IK block's numeric solver on an arm of no closed form, seeded as the
# block seeds it, against KDL's LMA on the same poses and seeds. The solutions are the
# generating q to 1e-10 rad; a solve is faster than LMA's (a bound a 10x slowdown breaks).
rled_add_benchmark(ik_block_benchmark
  SOURCES ${CMAKE_CURRENT_LIST_DIR}/ik_block_benchmark.cc
  LIBS rled::manipulator rled::parsers ${orocos_kdl_LIBRARIES}
  EXPECT
    "BM_IkBlockSolve:failure_rate==0"
    "BM_IkBlockSolve:max_q_error_rad<1e-10"
    "BM_IkBlockSolve:kdl_lma_over_rled>3")
target_include_directories(ik_block_benchmark PRIVATE ${orocos_kdl_INCLUDE_DIRS})
target_compile_definitions(ik_block_benchmark PRIVATE RLED_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                           EIGEN_MALLOC_ALREADY_ALIGNED=1)
