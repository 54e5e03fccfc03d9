# The manipulator benchmark (issue 3): rled against Orocos KDL on the paper's arm.
# Included by tests/benchmarks/CMakeLists.txt with include(manipulator.cmake OPTIONAL).
# KDL has no imported target (BUILD-NOTES.md); never build it with -march=native.
find_package(orocos_kdl REQUIRED CONFIG)
rled_add_benchmark(manipulator_benchmark
  SOURCES ${CMAKE_CURRENT_LIST_DIR}/manipulator_benchmark.cc
  LIBS rled::manipulator ${orocos_kdl_LIBRARIES})
target_include_directories(manipulator_benchmark PRIVATE ${orocos_kdl_INCLUDE_DIRS})
