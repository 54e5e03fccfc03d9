# Google Benchmark programs. README.md, "Benchmarks", says how to run them.
rled_add_benchmark(framework_benchmark
  SOURCES framework_benchmark.cc ${PROJECT_SOURCE_DIR}/tests/support/allocation_counter.cc
  LIBS rled::framework rled::diagrams)
target_include_directories(framework_benchmark PRIVATE ${PROJECT_BINARY_DIR}/include)
rled_add_benchmark(reference_scenario_benchmark
  SOURCES reference_scenario_benchmark.cc
  LIBS rled::diagrams)
# The smoke run simulates 0.5 s instead of 8 (about a second in all).
set_tests_properties(reference_scenario_benchmark.smoke PROPERTIES ENVIRONMENT "RLED_BENCH_DURATION=0.5")
if(TARGET rled::manipulator)
  include(manipulator.cmake OPTIONAL)
endif()
rled_add_benchmark(tuning_benchmark
  SOURCES tuning_benchmark.cc
  LIBS rled::tuning)
# The smoke run: 12 evaluations of 0.3 s instead of 1,000 of 8 s.
set_tests_properties(tuning_benchmark.smoke PROPERTIES ENVIRONMENT "RLED_BENCH_EVALS=12;RLED_BENCH_DURATION=0.3")
