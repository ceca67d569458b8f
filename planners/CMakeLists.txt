# planners: belief dynamics (MLO), the direct planner (Ipopt), the hierarchical planner
# (mode sequences, Algorithm 1 on pagmo2's differential evolution), B-LQR math. ipopt/ is the
# direct planner's Ipopt solve and its solver worker processes: internal, its headers not installed.
hpomdp_add_library(planners
  SOURCES
    belief_dynamics.cc
    linear_gaussian_belief_dynamics.cc
    hybrid_belief_dynamics.cc
    direct_transcription.cc
    ipopt/child_process_pool.cc
    ipopt/ipopt_messages.cc
    ipopt/ipopt_solve.cc
    direct_planner.cc
    mode_sequences.cc
    rbf_interpolant.cc
    mode_goals.cc
    hierarchical_planner.cc
    blqr.cc
    planner_block.cc
    blqr_controller.cc
  PUBLIC_DEPS Eigen3::Eigen hpomdp::framework hpomdp::systems hpomdp::estimators
  PRIVATE_DEPS PkgConfig::IPOPT Pagmo::pagmo Threads::Threads
  EXCLUDE_DIRS ipopt)
