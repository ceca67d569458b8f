hpomdp_add_benchmark(belief_update_bench SOURCES belief_update_bench.cc
  LIBS hpomdp::estimators hpomdp::benchmarking)
