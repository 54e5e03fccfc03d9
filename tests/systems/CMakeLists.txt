# Tests of systems/, mirroring its folders.
# RLED_DEV_SKIP_SYSTEMS skips the manipulator while it is being written.
if(NOT RLED_DEV_SKIP_SYSTEMS AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/manipulator/CMakeLists.txt)
  add_subdirectory(manipulator)
endif()
add_subdirectory(trajectories)
add_subdirectory(actuators)
add_subdirectory(disturbances)
add_subdirectory(manipulator_blocks)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/controllers/CMakeLists.txt)  # written concurrently
  add_subdirectory(controllers)
endif()
