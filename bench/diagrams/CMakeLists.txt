hpomdp_add_benchmark(hierarchical_planner_bench SOURCES hierarchical_planner_bench.cc
  LIBS hpomdp::diagrams)
hpomdp_add_benchmark(insertion_loop_bench SOURCES insertion_loop_bench.cc LIBS hpomdp::diagrams)
