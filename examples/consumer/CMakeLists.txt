# A project of a user's own that uses an installed hpomdp:
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=<hpomdp install prefix>
cmake_minimum_required(VERSION 3.22)
project(hpomdp_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(hpomdp REQUIRED)

add_executable(consumer main.cc)
target_link_libraries(consumer PRIVATE hpomdp::framework)

# Microbenchmarks of the user's own blocks (damped_oscillator.h) with hpomdp::benchmarking, which
# hpomdp installs when it was built with Google Benchmark. Linking it links its allocation
# counter's malloc replacement once; consumer_bench has its own main (BENCHMARK_MAIN).
if(TARGET hpomdp::benchmarking)
  add_executable(consumer_bench bench.cc)
  target_link_libraries(consumer_bench PRIVATE hpomdp::benchmarking)
endif()
