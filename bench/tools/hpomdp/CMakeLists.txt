# The gather of a run over MPI ranks (docs/scaling.md; run it under `mpirun -n 2`): the tool's
# own distribution sources, which the library does not hold.
if(HPOMDP_WITH_MPI)
  hpomdp_add_benchmark(gather_bench SOURCES gather_bench.cc
    ${PROJECT_SOURCE_DIR}/tools/hpomdp/run_distribution_mpi.cc
    LIBS hpomdp_tool MPI::MPI_CXX Threads::Threads)
endif()
