hpomdp_add_test(linear_gaussian_belief_dynamics_test
  SOURCES linear_gaussian_belief_dynamics_test.cc LIBS hpomdp::planners)
hpomdp_add_test(child_process_pool_test SOURCES child_process_pool_test.cc LIBS hpomdp::planners)
hpomdp_add_test(direct_planner_test
  SOURCES direct_planner_test.cc LIBS hpomdp::planners)
hpomdp_add_test(blqr_test
  SOURCES blqr_test.cc LIBS hpomdp::planners)
hpomdp_add_test(hybrid_belief_dynamics_test
  SOURCES hybrid_belief_dynamics_test.cc LIBS hpomdp::planners hpomdp::benchmarking)
hpomdp_add_test(planner_block_test SOURCES planner_block_test.cc LIBS hpomdp::planners)
hpomdp_add_test(blqr_controller_test SOURCES blqr_controller_test.cc LIBS hpomdp::planners)
hpomdp_add_test(mode_sequences_test SOURCES mode_sequences_test.cc LIBS hpomdp::planners)
hpomdp_add_test(rbf_interpolant_test SOURCES rbf_interpolant_test.cc LIBS hpomdp::planners)
hpomdp_add_test(mode_goals_test SOURCES mode_goals_test.cc LIBS hpomdp::planners)
hpomdp_add_test(direct_transcription_test
  SOURCES direct_transcription_test.cc LIBS hpomdp::planners)
