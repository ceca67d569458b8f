# The bouncing ball lives in systems/; the framework tests use it as a plant.
set(framework_test_libs hpomdp::framework hpomdp::systems GTest::gmock)
hpomdp_add_test(simulator_test SOURCES simulator_test.cc LIBS ${framework_test_libs})
hpomdp_add_test(diagram_builder_test SOURCES diagram_builder_test.cc LIBS ${framework_test_libs})
# SecondOrderAutoDiff's in-place products and LazyProductInto against the operators and Eigen.
hpomdp_add_test(second_order_autodiff_test SOURCES second_order_autodiff_test.cc
  LIBS ${framework_test_libs})
foreach(class context leaf_system diagram cvode_integrator)
  hpomdp_add_test(${class}_test SOURCES ${class}_test.cc LIBS ${framework_test_libs})
endforeach()
# hpomdp::benchmarking's loops, run through Google Benchmark with a reporter that keeps counters.
hpomdp_add_test(system_benchmark_test SOURCES system_benchmark_test.cc
  LIBS ${framework_test_libs} hpomdp::benchmarking)
