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
    run_message.cc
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

# The runs over MPI ranks (docs/scaling.md) are the tool's, not the library's: the installed
# package does not depend on MPI. Without HPOMDP_WITH_MPI, run_distribution_local.cc is the
# one-process transport.
if(HPOMDP_WITH_MPI)
  set(hpomdp_transport run_distribution_mpi.cc)
else()
  set(hpomdp_transport run_distribution_local.cc)
endif()
add_executable(hpomdp hpomdp_main.cc distributed_runs.cc run_distribution.cc
  ${hpomdp_transport})
target_link_libraries(hpomdp PRIVATE hpomdp::diagrams nlohmann_json::nlohmann_json CLI11::CLI11
  Threads::Threads hpomdp_options)
if(HPOMDP_WITH_MPI)
  target_link_libraries(hpomdp PRIVATE MPI::MPI_CXX)
endif()
install(TARGETS hpomdp RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
