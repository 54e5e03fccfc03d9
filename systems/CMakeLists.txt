if(NOT RLED_DEV_SKIP_SYSTEMS AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/manipulator/CMakeLists.txt)
  add_subdirectory(manipulator)
endif()
