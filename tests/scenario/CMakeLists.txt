# Scenario files: errors, the round trip of every shipped file, the writer's defaults.
hpomdp_add_test(scenario_file_test SOURCES scenario_file_test.cc LIBS hpomdp::scenario)
