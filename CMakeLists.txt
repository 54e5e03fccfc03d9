cmake_minimum_required(VERSION 3.25)
project(rled VERSION 0.1.0 DESCRIPTION "Simulation and control of rigid-link electrically-driven arms" LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(RLED_BUILD_TESTS "Build the GoogleTest suite" ON)
option(RLED_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(RLED_WARNINGS_AS_ERRORS "Treat compiler warnings as errors" OFF)

list(APPEND CMAKE_MODULE_PATH "${PROJECT_SOURCE_DIR}/cmake")
include(GNUInstallDirs)
include(RledHelpers)

# Dependencies (see README.md, "Dependencies", for what each one is for).
find_package(Eigen3 3.4 REQUIRED CONFIG)
find_package(SUNDIALS 6.4 REQUIRED CONFIG COMPONENTS cvode nvecserial sunmatrixdense sunlinsoldense)
find_package(PkgConfig REQUIRED)
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)
find_package(NLopt 2.7 REQUIRED CONFIG HINTS /usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/cmake/nlopt_cxx)

# Public headers are included as "rled/<folder>/<file>.h", both in this tree and
# from an installed package. In the tree, build/include/rled points at the source root.
file(MAKE_DIRECTORY "${PROJECT_BINARY_DIR}/include")
file(CREATE_LINK "${PROJECT_SOURCE_DIR}" "${PROJECT_BINARY_DIR}/include/rled" SYMBOLIC)

add_subdirectory(framework)
add_subdirectory(systems)
add_subdirectory(diagrams)
add_subdirectory(apps)

if(RLED_BUILD_TESTS OR RLED_BUILD_BENCHMARKS)
  enable_testing()
  add_subdirectory(tests)
endif()

rled_install_package()
