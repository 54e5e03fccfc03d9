# Google Benchmark programs. README.md, "Benchmarks", says how to run them.
rled_add_benchmark(framework_benchmark
  SOURCES framework_benchmark.cc ${PROJECT_SOURCE_DIR}/tests/support/allocation_counter.cc
  LIBS rled::framework rled::diagrams)
target_include_directories(framework_benchmark PRIVATE ${PROJECT_BINARY_DIR}/include)
if(TARGET rled::manipulator)
  include(manipulator.cmake OPTIONAL)
endif()
