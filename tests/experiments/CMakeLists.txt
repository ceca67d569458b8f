hpomdp_add_test(closed_loop_test SOURCES closed_loop_test.cc LIBS hpomdp::experiments
  hpomdp_estimator_references LABELS long)
hpomdp_add_test(experiment_test SOURCES experiment_test.cc LIBS hpomdp::experiments)
hpomdp_add_test(experiment_summary_test SOURCES experiment_summary_test.cc LIBS hpomdp::experiments
  nlohmann_json::nlohmann_json)
# Both check the outputs against the page that documents them.
target_compile_definitions(experiment_test PRIVATE
  HPOMDP_OUTPUTS_DOC="${PROJECT_SOURCE_DIR}/docs/outputs.md")
target_compile_definitions(experiment_summary_test PRIVATE
  HPOMDP_OUTPUTS_DOC="${PROJECT_SOURCE_DIR}/docs/outputs.md")
# The shipped walled files against the scenarios built in code (tests/scenario/walled_scenario.h):
# the same fields and the same closed-loop runs.
hpomdp_add_test(compiled_scenarios_test SOURCES compiled_scenarios_test.cc
  LIBS hpomdp::experiments nlohmann_json::nlohmann_json)
# Plan times on 1 and 2 threads agree (the one wall-clock comparison; see the test's comment):
# 8 runs of the direct planner, about 15 s in the release build on an idle machine. Long and
# alone, so that neither the sanitizers nor another test skew it.
# (One CTest test for the one gtest, so that it can carry RUN_SERIAL.)
add_executable(plan_time_threads_test plan_time_threads_test.cc)
target_include_directories(plan_time_threads_test PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(plan_time_threads_test PRIVATE hpomdp::experiments GTest::gtest
  GTest::gtest_main hpomdp_options)
add_test(NAME PlanTimeThreadsTest COMMAND plan_time_threads_test)
set_tests_properties(PlanTimeThreadsTest PROPERTIES LABELS long RUN_SERIAL TRUE TIMEOUT 600)
# Faults in the closed loop (docs/faults.md): dropout, kidnapping, failed solves; a few runs each.
hpomdp_add_test(fault_test SOURCES fault_test.cc LIBS hpomdp::experiments)
# Many-seed fault sweeps (dropout length, model mismatch): 8 tests of 10 runs, labelled long.
hpomdp_add_test(fault_long_test SOURCES fault_long_test.cc LIBS hpomdp::experiments
  hpomdp_estimator_references LABELS long)
# Scenario fields the closed loop uses: mixture start, drawn true start, region-mass estimators,
# plant walls apart from the estimator's limits.
hpomdp_add_test(scenario_start_test SOURCES scenario_start_test.cc LIBS hpomdp::experiments)
# The insertion scenario's closed loop with the Bullet scene as the plant.
hpomdp_add_test(insertion_loop_test SOURCES insertion_loop_test.cc LIBS hpomdp::experiments)
# Ten hierarchical insertion runs on two threads (about 40 s of CPU): labelled long.
hpomdp_add_test(insertion_experiment_test SOURCES insertion_experiment_test.cc
  LIBS hpomdp::experiments LABELS long)
# The runs a rank holds (docs/scaling.md).
hpomdp_add_test(mpi_rank_share_test SOURCES mpi_rank_share_test.cc LIBS hpomdp::experiments)
