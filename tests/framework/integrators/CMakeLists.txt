# Integrator tests, one per integrator; test_systems.h holds the test problems.
# Steps must not allocate: tests/support/allocation_counter.cc counts operator new;
# malloc_counter.cc also sees C allocations (CVODE's).
set(RLED_ALLOCATION_COUNTER ${PROJECT_SOURCE_DIR}/tests/support/allocation_counter.cc)
rled_add_test(explicit_euler_integrator_test
  SOURCES explicit_euler_integrator_test.cc ${RLED_ALLOCATION_COUNTER} LIBS rled::framework GTest::gmock)
rled_add_test(runge_kutta4_integrator_test
  SOURCES runge_kutta4_integrator_test.cc ${RLED_ALLOCATION_COUNTER} LIBS rled::framework GTest::gmock)
rled_add_test(dormand_prince54_integrator_test
  SOURCES dormand_prince54_integrator_test.cc ${RLED_ALLOCATION_COUNTER} LIBS rled::framework GTest::gmock)
rled_add_test(cvode_integrator_test
  SOURCES cvode_integrator_test.cc malloc_counter.cc LIBS rled::framework GTest::gmock)
