foreach(block adder constant_vector_source demultiplexer gain matrix_gain multiplexer
              pass_through random_source zero_order_hold steady_state_allocation)
  hpomdp_add_test(${block}_test SOURCES ${block}_test.cc LIBS hpomdp::systems)
endforeach()
