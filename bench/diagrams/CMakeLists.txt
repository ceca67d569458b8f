hpomdp_add_benchmark(hierarchical_planner_bench SOURCES hierarchical_planner_bench.cc
  LIBS hpomdp::diagrams)
