# hpomdp::benchmarking: what the project's own benchmarks use, for users who microbenchmark their
# blocks: the heap-allocation counter and Google Benchmark loops over a periodic step and over
# CalcTimeDerivatives. Built only when Google Benchmark is found (HPOMDP_HAVE_BENCHMARKING).
add_library(hpomdp_benchmarking allocation_counter.cc system_benchmark.cc)
add_library(hpomdp::benchmarking ALIAS hpomdp_benchmarking)
set_target_properties(hpomdp_benchmarking PROPERTIES EXPORT_NAME benchmarking
  OUTPUT_NAME hpomdp_benchmarking)
target_include_directories(hpomdp_benchmarking PUBLIC
  $<BUILD_INTERFACE:${HPOMDP_INCLUDE_ROOT}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(hpomdp_benchmarking PUBLIC hpomdp_framework benchmark::benchmark
  PRIVATE $<BUILD_INTERFACE:hpomdp_options>)
install(TARGETS hpomdp_benchmarking EXPORT hpomdpTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(FILES allocation_counter.h system_benchmark.h
  DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/hpomdp/framework/benchmarking)
