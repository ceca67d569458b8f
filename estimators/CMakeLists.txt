# estimators: Gaussian region masses, hybrid belief math, and the estimator and guard-monitor blocks.
hpomdp_add_library(estimators
  SOURCES
    normal_distribution.cc
    hybrid_belief.cc
    gaussian_region_mass.cc
    mode_transition.cc
    filter_math.cc
    hybrid_belief_update.cc
    mlo_belief_step.cc
    belief_estimator.cc
    hybrid_belief_estimator.cc
    censored_region_split.cc
    hypothesis_mixture.cc
    imm_belief_update.cc
    imm_belief_estimator.cc
    estimator_kinds.cc
    guard_monitor.cc
    gaussian_truncation.cc
  PUBLIC_DEPS Eigen3::Eigen hpomdp::framework hpomdp::systems)
