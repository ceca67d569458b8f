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
    port_base.cc
    runge_kutta4_integrator.cc
    simulator.cc
    state.cc
    system.cc
    thread_cpu_time.cc
    vector_log_sink.cc
    math/cholesky.cc
  PUBLIC_DEPS Eigen3::Eigen
  PRIVATE_DEPS SUNDIALS::cvode
  EXCLUDE_DIRS benchmarking)
# Its headers are installed by its own target (hpomdp_add_library leaves the folder out).
if(HPOMDP_HAVE_BENCHMARKING)
  add_subdirectory(benchmarking)
endif()
