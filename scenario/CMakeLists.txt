# scenario: the Scenario, its YAML file format (one table of fields for the reader, the writer, the
# round-trip test and the docs) and the built-in scenarios.
hpomdp_add_library(scenario
  SOURCES
    built_in_scenarios.cc
    field_readers.cc
    insertion_plant_format.cc
    mode_fields.cc
    planner_fields.cc
    plant_fields.cc
    plant_format.cc
    region_mass_fields.cc
    scenario_fields.cc
    scenario_file.cc
    scenario_regions.cc
    scenario_start.cc
    scenario_summary.cc
    scenario_writer.cc
    start_fields.cc
    yaml_field.cc
  PUBLIC_DEPS hpomdp::planners hpomdp::insertion hpomdp::systems hpomdp::estimators
    hpomdp::framework yaml-cpp)
# Built-in scenarios are the shipped files: found in the source tree by a build-tree program, in
# <prefix>/share/hpomdp/scenarios by an installed one (ScenarioSearchPath, built_in_scenarios.h).
target_compile_definitions(hpomdp_scenario PRIVATE
  HPOMDP_SOURCE_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/scenarios")
install(DIRECTORY ${PROJECT_SOURCE_DIR}/scenarios/
  DESTINATION ${CMAKE_INSTALL_DATADIR}/hpomdp/scenarios FILES_MATCHING PATTERN "*.yaml")
