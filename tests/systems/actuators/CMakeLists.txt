# Tests of systems/actuators: one file per class. Each links the allocation counter
# (tests/support) to check that the Calc methods allocate nothing.
foreach(name dc_motor_parameters_test dc_motors_test)
  rled_add_test(${name}
    SOURCES ${name}.cc ${CMAKE_CURRENT_SOURCE_DIR}/../../support/allocation_counter.cc
    LIBS rled::actuators GTest::gmock)
endforeach()
