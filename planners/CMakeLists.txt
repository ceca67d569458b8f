# planners: belief dynamics (MLO), the direct planner (Ipopt), the hierarchical planner
# (mode sequences, Algorithm 1 on pagmo2's differential evolution), B-LQR math.
hpomdp_add_library(planners
  SOURCES
    belief_dynamics.cc
    linear_gaussian_belief_dynamics.cc
    hybrid_belief_dynamics.cc
    direct_transcription.cc
    child_process_pool.cc
    ipopt_solve.cc
    direct_planner.cc
    mode_sequences.cc
    rbf_interpolant.cc
    mode_goals.cc
    hierarchical_planner.cc
    blqr.cc
    planner_block.cc
    blqr_controller.cc
  PUBLIC_DEPS Eigen3::Eigen hpomdp::framework hpomdp::systems hpomdp::estimators
  PRIVATE_DEPS PkgConfig::IPOPT Pagmo::pagmo Threads::Threads)
