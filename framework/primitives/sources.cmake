# Primitive block sources, relative to framework/.
list(APPEND RLED_FRAMEWORK_SOURCES
  primitives/adder.cc
  primitives/constant_source.cc
  primitives/demultiplexer.cc
  primitives/discrete_state_space.cc
  primitives/discrete_transfer_function.cc
  primitives/gain.cc
  primitives/multiplexer.cc
  primitives/quantizer.cc
  primitives/rate_limiter.cc
  primitives/saturation.cc
  primitives/time_function_source.cc
  primitives/unit_delay.cc
  primitives/vector_log.cc
  primitives/vector_logger.cc
  primitives/zero_order_hold.cc
)
