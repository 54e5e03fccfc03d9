# rled::tuning — offline tuning of the controller gains with NLopt (docs/tuning.md);
# rled::tuning_mpi — the same evaluations on MPI ranks, built when MPI is found.
find_package(Threads REQUIRED)
rled_add_library(tuning
  SOURCES
    tuning_spec.cc
    parameter_space.cc
    cost.cc
    evaluator.cc
    tuner.cc
    tuning_output.cc
  PUBLIC_LIBS rled::diagrams
  PRIVATE_LIBS NLopt::nlopt_cxx yaml-cpp Threads::Threads)

find_package(MPI COMPONENTS CXX QUIET)
if(MPI_CXX_FOUND)
  rled_add_library(tuning_mpi
    SOURCES mpi_evaluator.cc
    PUBLIC_LIBS rled::tuning
    PRIVATE_LIBS MPI::MPI_CXX Threads::Threads)
  set(RLED_HAVE_MPI ON CACHE INTERNAL "rled::tuning_mpi is built")
else()
  set(RLED_HAVE_MPI OFF CACHE INTERNAL "rled::tuning_mpi is built")
endif()
