# The closed loop's steady-state step, planner aside, allocates nothing (the counter is
# hpomdp::benchmarking's).
hpomdp_add_test(closed_loop_allocation_test SOURCES closed_loop_allocation_test.cc
  LIBS hpomdp::diagrams hpomdp::benchmarking)
# The hierarchical planner on walled (a few plans, about 10 s in the release build).
hpomdp_add_test(hierarchical_planner_test SOURCES hierarchical_planner_test.cc
  LIBS hpomdp::diagrams)
