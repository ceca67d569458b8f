hpomdp_add_benchmark(framework_bench SOURCES framework_bench.cc
  LIBS hpomdp::systems hpomdp::benchmarking)
