# Scenario files: errors, the round trip of every shipped file, the writer's defaults.
hpomdp_add_test(scenario_file_test SOURCES scenario_file_test.cc LIBS hpomdp::scenario)
# The table of the format's fields: each read, written and compared; the docs list them.
hpomdp_add_test(scenario_fields_test SOURCES scenario_fields_test.cc LIBS hpomdp::scenario)
target_compile_definitions(scenario_fields_test PRIVATE
  HPOMDP_SCENARIO_FORMAT_DOC="${PROJECT_SOURCE_DIR}/docs/scenario-format.md")
