# Tests of systems/controllers: one file per class, plus the closed-loop smoke test of the
# sliding-mode controller (and the PID baseline) on the paper's arm. Each links the
# allocation counter (tests/support) to check that evaluations allocate nothing.
foreach(name third_order_model_test sliding_mode_law_test sliding_mode_controller_test
             pid_voltage_controller_test computed_torque_controller_test sliding_mode_closed_loop_test)
  rled_add_test(${name}
    SOURCES ${name}.cc ${CMAKE_CURRENT_SOURCE_DIR}/../../support/allocation_counter.cc
    LIBS rled::controllers GTest::gmock)
endforeach()
