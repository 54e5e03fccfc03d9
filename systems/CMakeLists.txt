# Domain math (no framework dependency) and the thin blocks over it.
# RLED_DEV_SKIP_SYSTEMS skips the manipulator while it is being written.
if(NOT RLED_DEV_SKIP_SYSTEMS AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/manipulator/CMakeLists.txt)
  add_subdirectory(manipulator)
endif()
add_subdirectory(trajectories)
add_subdirectory(actuators)
add_subdirectory(disturbances)
add_subdirectory(manipulator_blocks)
add_subdirectory(controllers)
