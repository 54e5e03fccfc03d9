cmake_minimum_required(VERSION 3.25)
project(outside CXX)
# A project outside rled that uses it as an installed package.
find_package(rled CONFIG REQUIRED)
add_executable(outside main.cc)
target_link_libraries(outside PRIVATE rled::framework)
