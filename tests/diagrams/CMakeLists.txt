# Tests of diagrams/: scenario files, the reference diagram and its runs.
foreach(name scenario_yaml_test reference_diagram_test scenario_run_test desired_motion_table_test
             n_joint_diagram_test arm_scenarios_test arm_energy_test numeric_ik_arm_test)
  rled_add_test(${name} SOURCES ${name}.cc LIBS rled::diagrams GTest::gmock)
  target_compile_definitions(${name} PRIVATE RLED_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endforeach()
add_subdirectory(tuning)

# The arm library of diagrams/robots/, checked through peers rather than rled's own loader:
# kdl_parser (Debian libkdl-parser-dev) reads each URDF into Orocos KDL, urdfdom
# (liburdfdom-dev) reads limits and inertias, yaml-cpp the motors files. kdl_parser's CMake
# and pkg-config files require ROS packages (rosconsole, urdf) that Debian ships only with ROS,
# so its library and header are found directly; urdfdom's pkg-config file works as is.
find_package(orocos_kdl REQUIRED CONFIG)
find_package(yaml-cpp REQUIRED CONFIG)
find_package(PkgConfig REQUIRED)
pkg_check_modules(URDFDOM REQUIRED IMPORTED_TARGET urdfdom)
find_library(KDL_PARSER_LIBRARY kdl_parser REQUIRED)
find_path(KDL_PARSER_INCLUDE_DIR kdl_parser/kdl_parser.hpp REQUIRED)
rled_add_test(robot_files_test SOURCES robot_files_test.cc
  LIBS rled::manipulator rled::actuators ${KDL_PARSER_LIBRARY} PkgConfig::URDFDOM ${orocos_kdl_LIBRARIES} yaml-cpp)
target_include_directories(robot_files_test PRIVATE ${KDL_PARSER_INCLUDE_DIR} ${orocos_kdl_INCLUDE_DIRS}
  ${PROJECT_SOURCE_DIR}/tests/systems/manipulator)
target_compile_definitions(robot_files_test PRIVATE RLED_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  # As kdl_comparison_test (tests/systems/manipulator/CMakeLists.txt): Debian's KDL is built
  # without AddressSanitizer; keep Eigen's malloc assumption under ASan.
  EIGEN_MALLOC_ALREADY_ALIGNED=1)
