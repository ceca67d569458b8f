# diagrams: scenarios, closed-loop assembly, experiments, and the hpomdp tool.
hpomdp_add_library(diagrams
  SOURCES
    closed_loop.cc
    episode.cc
    experiment.cc
    experiment_summary.cc
    interrupt.cc
    output_folder.cc
    run_progress.cc
    scenario.cc
    svg_figure.cc
    version.cc
  PUBLIC_DEPS hpomdp::planners hpomdp::systems hpomdp::estimators hpomdp::framework
  PRIVATE_DEPS nlohmann_json::nlohmann_json Threads::Threads)
set_source_files_properties(version.cc PROPERTIES
  COMPILE_DEFINITIONS HPOMDP_VERSION="${PROJECT_VERSION}")

add_executable(hpomdp hpomdp_main.cc)
target_link_libraries(hpomdp PRIVATE hpomdp::diagrams nlohmann_json::nlohmann_json CLI11::CLI11
  hpomdp_options)
install(TARGETS hpomdp RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
