# systems: the hybrid model (hybrid/: guard sets, modes, mode graph), plant and primitive blocks.
hpomdp_add_library(systems
  SOURCES
    adder.cc
    constant_vector_source.cc
    demultiplexer.cc
    gain.cc
    matrix_gain.cc
    multiplexer.cc
    pass_through.cc
    random_source.cc
    zero_order_hold.cc
    sensor_dropout.cc
    bouncing_ball.cc
    hybrid_plant.cc
    noisy_sensor.cc
    continuous_hybrid_plant.cc
    hybrid/guard_set.cc
    hybrid/hybrid_model.cc
  PUBLIC_DEPS Eigen3::Eigen hpomdp::framework
  EXCLUDE_DIRS insertion)
# The Bullet scene is a target of its own (hpomdp::insertion), so only it links Bullet.
add_subdirectory(insertion)
