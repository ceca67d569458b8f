hpomdp_add_benchmark(direct_planner_bench
  SOURCES direct_planner_bench.cc LIBS hpomdp::planners)
