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
    insertion_episode.cc
    insertion_figure.cc
    insertion_loop.cc
    insertion_scenario.cc
    scenario.cc
    scenario_file.cc
    scenario_regions.cc
    scenario_start.cc
    scenario_summary.cc
    scenario_writer.cc
    svg_figure.cc
    version.cc
    yaml_field.cc
  PUBLIC_DEPS hpomdp::planners hpomdp::insertion hpomdp::systems hpomdp::estimators hpomdp::framework
  PRIVATE_DEPS nlohmann_json::nlohmann_json Threads::Threads yaml-cpp)
set_source_files_properties(version.cc PROPERTIES
  COMPILE_DEFINITIONS HPOMDP_VERSION="${PROJECT_VERSION}")
# Built-in scenarios are the shipped files: found in the source tree by a build-tree program, in
# <prefix>/share/hpomdp/scenarios by an installed one (ScenarioSearchPath, scenario_file.h).
target_compile_definitions(hpomdp_diagrams PRIVATE
  HPOMDP_SOURCE_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/scenarios")
install(DIRECTORY ${PROJECT_SOURCE_DIR}/scenarios/
  DESTINATION ${CMAKE_INSTALL_DATADIR}/hpomdp/scenarios FILES_MATCHING PATTERN "*.yaml")

add_executable(hpomdp hpomdp_main.cc)
target_link_libraries(hpomdp PRIVATE hpomdp::diagrams nlohmann_json::nlohmann_json CLI11::CLI11
  hpomdp_options)
install(TARGETS hpomdp RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
