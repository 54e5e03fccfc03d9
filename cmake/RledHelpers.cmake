# Helpers shared by every folder's CMakeLists.txt.

# -Wno-restrict: GCC 12 at -O3 reports a false -Wrestrict in std::string's
# operator+ (GCC bug 105329); the code it flags is the standard library's.
set(RLED_WARNING_FLAGS -Wall -Wextra -Wpedantic $<$<CXX_COMPILER_ID:GNU>:-Wno-restrict>)

# rled_add_library(<name> SOURCES <files...> [PUBLIC_LIBS <targets...>] [PRIVATE_LIBS <targets...>])
# Defines target rled_<name> with alias rled::<name>, exported as rled::<name>.
function(rled_add_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;PUBLIC_LIBS;PRIVATE_LIBS" ${ARGN})
  set(target rled_${name})
  add_library(${target} ${ARG_SOURCES})
  add_library(rled::${name} ALIAS ${target})
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${name} OUTPUT_NAME rled_${name}
                                             POSITION_INDEPENDENT_CODE ON)
  target_include_directories(${target} PUBLIC
    $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_compile_features(${target} PUBLIC cxx_std_20)
  target_compile_options(${target} PRIVATE ${RLED_WARNING_FLAGS}
                         $<$<BOOL:${RLED_WARNINGS_AS_ERRORS}>:-Werror>)
  target_link_libraries(${target} PUBLIC ${ARG_PUBLIC_LIBS} PRIVATE ${ARG_PRIVATE_LIBS})
  install(TARGETS ${target} EXPORT rledTargets
          ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
          LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
  # Headers keep their folder: <prefix>/include/rled/<folder>/<file>.h
  file(RELATIVE_PATH rel "${PROJECT_SOURCE_DIR}" "${CMAKE_CURRENT_SOURCE_DIR}")
  install(DIRECTORY "${CMAKE_CURRENT_SOURCE_DIR}/"
          DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}/rled/${rel}"
          FILES_MATCHING PATTERN "*.h")
endfunction()

# rled_add_test(<name> SOURCES <files...> LIBS <targets...>)
# One GoogleTest executable; each TEST becomes a ctest test.
function(rled_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_compile_options(${name} PRIVATE ${RLED_WARNING_FLAGS}
                         $<$<BOOL:${RLED_WARNINGS_AS_ERRORS}>:-Werror>)
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest_main)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60
                       PROPERTIES ENVIRONMENT "RLED_TEST_TMPDIR=${CMAKE_CURRENT_BINARY_DIR}")
endfunction()

# rled_add_benchmark(<name> SOURCES <files...> LIBS <targets...> [EXPECT <specs...>])
# A Google Benchmark program; also registered as a ctest smoke test (label "benchmark")
# that runs each benchmark once with a minimal time, so benchmarks cannot rot. The smoke
# test runs under tests/benchmarks/check_benchmark.py, which fails on a benchmark's error
# (Google Benchmark itself exits with 0 after SkipWithError), on a counter that is not
# finite, and on a missed EXPECT ("NAME_REGEX:COUNTER OP BOUND", e.g.
# "BM_Gain.*/64/:vs_hand_written<12"); a run that misses only EXPECTs is measured once
# more and fails if it misses again. Needs Python3_EXECUTABLE (tests/benchmarks).
function(rled_add_benchmark name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS;EXPECT" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_compile_options(${name} PRIVATE ${RLED_WARNING_FLAGS})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} benchmark::benchmark)
  set(expectations "")
  foreach(spec IN LISTS ARG_EXPECT)
    list(APPEND expectations --expect "${spec}")
  endforeach()
  add_test(NAME ${name}.smoke
           COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tests/benchmarks/check_benchmark.py
                   ${expectations} -- $<TARGET_FILE:${name}> --benchmark_min_time=0.001)
  set_tests_properties(${name}.smoke PROPERTIES LABELS benchmark)
endfunction()

function(rled_install_package)
  include(CMakePackageConfigHelpers)
  install(EXPORT rledTargets NAMESPACE rled:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/rled)
  configure_package_config_file("${PROJECT_SOURCE_DIR}/cmake/rledConfig.cmake.in"
    "${PROJECT_BINARY_DIR}/rledConfig.cmake" INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/rled)
  write_basic_package_version_file("${PROJECT_BINARY_DIR}/rledConfigVersion.cmake"
    COMPATIBILITY SameMinorVersion)
  install(FILES "${PROJECT_BINARY_DIR}/rledConfig.cmake" "${PROJECT_BINARY_DIR}/rledConfigVersion.cmake"
          DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/rled)
endfunction()
