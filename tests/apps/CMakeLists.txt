# Tests of apps/: the rled program end to end, run from its built path.
find_package(nlohmann_json 3.11 REQUIRED CONFIG)
rled_add_test(rled_simulate_test SOURCES rled_simulate_test.cc LIBS rled::framework nlohmann_json::nlohmann_json GTest::gmock)
target_compile_definitions(rled_simulate_test PRIVATE RLED_BINARY="$<TARGET_FILE:rled>")
add_dependencies(rled_simulate_test rled)
