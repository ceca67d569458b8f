# planners: belief dynamics (MLO), the direct planner (Ipopt), B-LQR math.
hpomdp_add_library(planners
  SOURCES
    belief_dynamics.cc
    linear_gaussian_belief_dynamics.cc
    direct_transcription.cc
    direct_planner.cc
    blqr.cc
  PUBLIC_DEPS Eigen3::Eigen
  PRIVATE_DEPS PkgConfig::IPOPT Threads::Threads)
