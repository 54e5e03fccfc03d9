# Command-line programs.
find_package(CLI11 2.1 REQUIRED CONFIG)
find_package(nlohmann_json 3.11 REQUIRED CONFIG)

add_executable(rled rled.cc demo_command.cc simulate_command.cc diagram_command.cc tune_command.cc gnuplot_figure.cc)
target_compile_options(rled PRIVATE ${RLED_WARNING_FLAGS} $<$<BOOL:${RLED_WARNINGS_AS_ERRORS}>:-Werror>)
# `mpirun -n N rled tune ...` (diagrams/tuning/mpi_evaluator.h), when MPI was found.
if(TARGET rled::tuning_mpi)
  target_link_libraries(rled PRIVATE rled::tuning_mpi)
  target_compile_definitions(rled PRIVATE RLED_HAVE_MPI)
endif()
target_link_libraries(rled PRIVATE rled::diagrams rled::tuning rled::framework CLI11::CLI11 nlohmann_json::nlohmann_json)
target_include_directories(rled PRIVATE ${PROJECT_BINARY_DIR}/include)
install(TARGETS rled RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
