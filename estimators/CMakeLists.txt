# estimators: hybrid models, guard sets, Gaussian region masses, hybrid belief math (pure functions).
# The system blocks (hybrid_belief_estimator, guard_monitor) are added by the lead.
hpomdp_add_library(estimators
  SOURCES
    normal_distribution.cc
    guard_set.cc
    hybrid_model.cc
    hybrid_belief.cc
  PUBLIC_DEPS Eigen3::Eigen)
