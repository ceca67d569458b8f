hpomdp_add_test(normal_distribution_test SOURCES normal_distribution_test.cc
  LIBS hpomdp::estimators)
hpomdp_add_test(hybrid_belief_test SOURCES hybrid_belief_test.cc LIBS hpomdp::estimators)
hpomdp_add_test(gaussian_region_mass_test SOURCES gaussian_region_mass_test.cc
  LIBS hpomdp::estimators)
hpomdp_add_test(hybrid_belief_update_test SOURCES hybrid_belief_update_test.cc
  LIBS hpomdp::estimators)
hpomdp_add_test(filter_math_test SOURCES filter_math_test.cc LIBS hpomdp::estimators)
hpomdp_add_test(mlo_belief_step_test SOURCES mlo_belief_step_test.cc LIBS hpomdp::estimators)
hpomdp_add_test(mode_transition_test SOURCES mode_transition_test.cc LIBS hpomdp::estimators)
hpomdp_add_test(hybrid_belief_estimator_test SOURCES hybrid_belief_estimator_test.cc
  LIBS hpomdp::estimators)
hpomdp_add_test(guard_monitor_test SOURCES guard_monitor_test.cc LIBS hpomdp::estimators)
hpomdp_add_test(gaussian_truncation_test SOURCES gaussian_truncation_test.cc
  LIBS hpomdp::estimators)
hpomdp_add_test(numerical_sweep_test SOURCES numerical_sweep_test.cc LIBS hpomdp::estimators)
hpomdp_add_test(measurement_dropout_test SOURCES measurement_dropout_test.cc LIBS hpomdp::estimators)
hpomdp_add_test(estimator_kinds_test SOURCES estimator_kinds_test.cc LIBS hpomdp::estimators)

# The reference filters and the scripted-sequence harness the estimator kinds are judged against
# (exact_posterior.h, particle_filter.h, consistency_harness.h): test helpers, one library.
add_library(hpomdp_estimator_references STATIC exact_posterior.cc particle_filter.cc
  scripted_sequences.cc consistency_harness.cc consistency_summary.cc)
target_include_directories(hpomdp_estimator_references PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(hpomdp_estimator_references PUBLIC hpomdp::estimators
  PRIVATE hpomdp_options)
hpomdp_add_test(exact_posterior_test SOURCES exact_posterior_test.cc
  LIBS hpomdp_estimator_references)
hpomdp_add_test(particle_filter_test SOURCES particle_filter_test.cc
  LIBS hpomdp_estimator_references)
hpomdp_add_test(consistency_harness_test SOURCES consistency_harness_test.cc
  LIBS hpomdp_estimator_references)
# The scripted walled model and the estimator's options and start belief against
# scenarios/walled.yaml as the closed loop reads it (hence hpomdp::diagrams).
hpomdp_add_test(scripted_sequences_test SOURCES scripted_sequences_test.cc
  LIBS hpomdp_estimator_references hpomdp::diagrams)
target_compile_definitions(scripted_sequences_test PRIVATE
  HPOMDP_WALLED_SCENARIO="${PROJECT_SOURCE_DIR}/scenarios/walled.yaml")
# The consistency table of estimator kinds on the scripted sequences, for the docs (not a test):
# `contact_consistency_report gpb1 imm --seeds 200`.
add_executable(contact_consistency_report contact_consistency_report.cc)
target_link_libraries(contact_consistency_report PRIVATE hpomdp_estimator_references
  hpomdp_options)
# Every scripted sequence, 200 seeds, against the reference (one CTest test per sequence; about
# 25 s in all in the release build on an idle machine, the two particle-filter sequences 6-7 s
# each): labelled long.
hpomdp_add_test(contact_consistency_test SOURCES contact_consistency_test.cc
  LIBS hpomdp_estimator_references LABELS long)
hpomdp_add_test(censored_region_split_test SOURCES censored_region_split_test.cc
  LIBS hpomdp_estimator_references hpomdp::estimators)
hpomdp_add_test(imm_belief_update_test SOURCES imm_belief_update_test.cc
  LIBS hpomdp_estimator_references hpomdp::estimators)
hpomdp_add_test(imm_belief_estimator_test SOURCES imm_belief_estimator_test.cc
  LIBS hpomdp_estimator_references hpomdp::estimators)
hpomdp_add_test(hypothesis_mixture_test SOURCES hypothesis_mixture_test.cc LIBS hpomdp::estimators)
