hpomdp_add_benchmark(insertion_scene_bench
  SOURCES insertion_scene_bench.cc LIBS hpomdp::insertion hpomdp::benchmarking)
