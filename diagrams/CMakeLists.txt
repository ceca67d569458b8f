# diagrams: the closed loop assembled from a scenario.
hpomdp_add_library(diagrams
  SOURCES
    closed_loop.cc
    insertion_loop.cc
  PUBLIC_DEPS hpomdp::scenario hpomdp::planners hpomdp::insertion hpomdp::systems
    hpomdp::estimators hpomdp::framework)
