hpomdp_add_benchmark(belief_update_bench SOURCES belief_update_bench.cc
  LIBS hpomdp::estimators hpomdp::benchmarking)
hpomdp_add_benchmark(imm_update_bench SOURCES imm_update_bench.cc
  LIBS hpomdp_estimator_references hpomdp::estimators hpomdp::benchmarking)
