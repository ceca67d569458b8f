# estimators: hybrid models, guard sets, Gaussian region masses, hybrid belief math (pure functions).
# The system blocks (hybrid_belief_estimator, guard_monitor) are added by the lead.
hpomdp_add_library(estimators
  SOURCES
    normal_distribution.cc
    guard_set.cc
    hybrid_model.cc
    hybrid_belief.cc
    gaussian_region_mass.cc
    mode_transition.cc
    hybrid_belief_update.cc
    mlo_belief_step.cc
    hybrid_belief_estimator.cc
    guard_monitor.cc
    gaussian_truncation.cc
  PUBLIC_DEPS Eigen3::Eigen hpomdp::framework)
