hpomdp_add_benchmark(hierarchical_planner_bench SOURCES hierarchical_planner_bench.cc
  LIBS hpomdp::diagrams)
hpomdp_add_benchmark(insertion_loop_bench SOURCES insertion_loop_bench.cc LIBS hpomdp::diagrams)
# The gather of a run over MPI ranks (docs/scaling.md; run it under `mpirun -n 2`): the tool's
# own distribution sources, which the library does not hold.
if(HPOMDP_WITH_MPI)
  hpomdp_add_benchmark(gather_bench SOURCES gather_bench.cc
    ${PROJECT_SOURCE_DIR}/diagrams/distributed_runs.cc
    ${PROJECT_SOURCE_DIR}/diagrams/run_distribution.cc
    ${PROJECT_SOURCE_DIR}/diagrams/run_distribution_mpi.cc
    LIBS hpomdp::diagrams MPI::MPI_CXX Threads::Threads)
endif()
