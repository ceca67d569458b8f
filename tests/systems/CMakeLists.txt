foreach(block adder constant_vector_source demultiplexer gain matrix_gain multiplexer
              pass_through random_source zero_order_hold hybrid_plant noisy_sensor bouncing_ball)
  hpomdp_add_test(${block}_test SOURCES ${block}_test.cc LIBS hpomdp::systems)
endforeach()
hpomdp_add_test(guard_set_test SOURCES guard_set_test.cc LIBS hpomdp::systems)
hpomdp_add_test(hybrid_model_test SOURCES hybrid_model_test.cc LIBS hpomdp::systems)
hpomdp_add_test(continuous_hybrid_plant_test SOURCES continuous_hybrid_plant_test.cc
  LIBS hpomdp::systems)
# The allocation counter is hpomdp::benchmarking's (the tests require Google Benchmark).
hpomdp_add_test(steady_state_allocation_test SOURCES steady_state_allocation_test.cc
  LIBS hpomdp::systems hpomdp::benchmarking)
hpomdp_add_test(insertion_scene_test SOURCES insertion_scene_test.cc
  LIBS hpomdp::insertion Threads::Threads)
hpomdp_add_test(sensor_dropout_test SOURCES sensor_dropout_test.cc LIBS hpomdp::systems)
hpomdp_add_test(insertion_contact_mode_test SOURCES insertion_contact_mode_test.cc
  LIBS hpomdp::insertion)
