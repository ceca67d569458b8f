# diagrams: scenarios, closed-loop assembly, experiments, and the hpomdp tool.
hpomdp_add_library(diagrams
  SOURCES
    closed_loop.cc
    episode.cc
    experiment.cc
    experiment_summary.cc
    insertion_episode.cc
    insertion_figure.cc
    insertion_loop.cc
    insertion_scenario.cc
    scenario.cc
    svg_figure.cc
  PUBLIC_DEPS hpomdp::planners hpomdp::insertion hpomdp::systems hpomdp::estimators hpomdp::framework
  PRIVATE_DEPS nlohmann_json::nlohmann_json Threads::Threads)

add_executable(hpomdp hpomdp_main.cc)
target_link_libraries(hpomdp PRIVATE hpomdp::diagrams nlohmann_json::nlohmann_json CLI11::CLI11
  hpomdp_options)
install(TARGETS hpomdp RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
