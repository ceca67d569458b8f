# planners: belief dynamics (MLO), the direct planner (Ipopt), B-LQR math.
hpomdp_add_library(planners
  SOURCES
    belief_dynamics.cc
    linear_gaussian_belief_dynamics.cc
    hybrid_belief_dynamics.cc
    direct_transcription.cc
    direct_planner.cc
    blqr.cc
    planner_block.cc
    blqr_controller.cc
  PUBLIC_DEPS Eigen3::Eigen hpomdp::framework hpomdp::systems hpomdp::estimators
  PRIVATE_DEPS PkgConfig::IPOPT Threads::Threads)
