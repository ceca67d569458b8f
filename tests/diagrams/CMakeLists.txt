hpomdp_add_test(closed_loop_test SOURCES closed_loop_test.cc LIBS hpomdp::diagrams LABELS long)
hpomdp_add_test(experiment_test SOURCES experiment_test.cc LIBS hpomdp::diagrams)
hpomdp_add_test(experiment_summary_test SOURCES experiment_summary_test.cc LIBS hpomdp::diagrams
  nlohmann_json::nlohmann_json)

# Behaviour identity of the walled experiment (see golden_check.cmake). About 20 s in the release
# build; labelled long, so the sanitizer pass skips it.
add_test(NAME walled_golden_outputs
  COMMAND ${CMAKE_COMMAND} -DTOOL=$<TARGET_FILE:hpomdp>
    -DGOLDEN=${CMAKE_CURRENT_SOURCE_DIR}/golden/walled_seed1
    -DOUT=${CMAKE_CURRENT_BINARY_DIR}/walled_golden_outputs
    -P ${CMAKE_CURRENT_SOURCE_DIR}/golden_check.cmake)
set_tests_properties(walled_golden_outputs PROPERTIES LABELS long TIMEOUT 600)
# The closed loop's steady-state step, planner aside, allocates nothing (the counter is
# hpomdp::benchmarking's).
hpomdp_add_test(closed_loop_allocation_test SOURCES closed_loop_allocation_test.cc
  LIBS hpomdp::diagrams hpomdp::benchmarking)
# The hierarchical planner on walled (a few plans, about 10 s in the release build).
hpomdp_add_test(hierarchical_planner_test SOURCES hierarchical_planner_test.cc
  LIBS hpomdp::diagrams)
# The insertion scenario's closed loop with the Bullet scene as the plant.
hpomdp_add_test(insertion_loop_test SOURCES insertion_loop_test.cc LIBS hpomdp::diagrams)
# Ten hierarchical insertion runs on two threads (about 40 s of CPU): labelled long.
hpomdp_add_test(insertion_experiment_test SOURCES insertion_experiment_test.cc
  LIBS hpomdp::diagrams LABELS long)
