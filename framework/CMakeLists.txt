hpomdp_add_library(framework
  SOURCES
    abstract_value.cc
    context.cc
    cvode_integrator.cc
    diagram.cc
    diagram_builder.cc
    input_port.cc
    leaf_system.cc
    output_port.cc
    runge_kutta4_integrator.cc
    simulator.cc
    state.cc
    system.cc
    vector_log_sink.cc
    math/cholesky.cc
  PUBLIC_DEPS Eigen3::Eigen
  PRIVATE_DEPS SUNDIALS::cvode)
