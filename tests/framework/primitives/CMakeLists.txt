# Primitive block tests (one rled_add_test per block).
foreach(block adder constant_source demultiplexer discrete_state_space gain multiplexer saturation time_function_source
              unit_delay vector_log vector_logger zero_order_hold)
  rled_add_test(${block}_test SOURCES ${block}_test.cc LIBS rled::framework GTest::gmock)
endforeach()
