# Tests of systems/disturbances: one file per class. Each links the allocation counter
# (tests/support) to check that the output calcs allocate nothing.
foreach(name band_limited_noise_source_test sinusoid_source_test)
  rled_add_test(${name}
    SOURCES ${name}.cc ${CMAKE_CURRENT_SOURCE_DIR}/../../support/allocation_counter.cc
    LIBS rled::disturbances GTest::gmock)
endforeach()
