# diagrams: the closed loop, one assembly with a slot for the plant (its kind), the estimator (its
# kind) and the planner (by name); the plant kinds and the planner kinds.
hpomdp_add_library(diagrams
  SOURCES
    closed_loop.cc
    hybrid_plant_kind.cc
    insertion_plant_kind.cc
    plant_kind.cc
    plant_kinds.cc
    plant_recorder.cc
    planner_kinds.cc
    scenario_planners.cc
  PUBLIC_DEPS hpomdp::scenario hpomdp::planners hpomdp::insertion hpomdp::systems
    hpomdp::estimators hpomdp::framework)
