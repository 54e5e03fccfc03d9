# Primitive block tests (one rled_add_test per block).
foreach(block adder constant_source demultiplexer discrete_state_space discrete_transfer_function gain multiplexer
              quantizer rate_limiter saturation time_function_source unit_delay vector_log vector_logger
              zero_order_hold)
  rled_add_test(${block}_test SOURCES ${block}_test.cc LIBS rled::framework GTest::gmock)
endforeach()
rled_add_test(discrete_blocks_allocation_test
  SOURCES discrete_blocks_allocation_test.cc ${PROJECT_SOURCE_DIR}/tests/support/allocation_counter.cc
  LIBS rled::framework)
