# Tests of diagrams/tuning/: the tuning spec, parameter space, cost, evaluator and tuner.
foreach(name tuning_spec_test parameter_space_test cost_test tuner_test)
  rled_add_test(${name} SOURCES ${name}.cc LIBS rled::tuning GTest::gmock)
  target_compile_definitions(${name} PRIVATE RLED_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endforeach()

# The MPI path with 2 ranks against the threaded path (same seed and budget).
if(TARGET rled::tuning_mpi)
  add_executable(tuning_mpi_test tuning_mpi_test.cc)
  target_compile_options(tuning_mpi_test PRIVATE ${RLED_WARNING_FLAGS} $<$<BOOL:${RLED_WARNINGS_AS_ERRORS}>:-Werror>)
  target_link_libraries(tuning_mpi_test PRIVATE rled::tuning_mpi rled::tuning)
  target_compile_definitions(tuning_mpi_test PRIVATE RLED_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_test(NAME tuning_mpi.two_ranks_equal_threaded
           COMMAND ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} 2 --oversubscribe $<TARGET_FILE:tuning_mpi_test>)
  set_tests_properties(tuning_mpi.two_ranks_equal_threaded PROPERTIES
    # ASAN_OPTIONS (read by the asan preset's build only): OpenMPI's plugins keep their
    # state until exit, which LeakSanitizer reports as leaks of OpenMPI's, not rled's.
    ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;OMPI_MCA_rmaps_base_oversubscribe=1;ASAN_OPTIONS=detect_leaks=0:abort_on_error=1"
    TIMEOUT 300 LABELS mpi)
endif()
