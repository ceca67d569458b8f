hpomdp_add_test(closed_loop_test SOURCES closed_loop_test.cc LIBS hpomdp::diagrams LABELS long)
hpomdp_add_test(experiment_test SOURCES experiment_test.cc LIBS hpomdp::diagrams)
hpomdp_add_test(experiment_summary_test SOURCES experiment_summary_test.cc LIBS hpomdp::diagrams
  nlohmann_json::nlohmann_json)
# Both check the outputs against the page that documents them.
target_compile_definitions(experiment_test PRIVATE
  HPOMDP_OUTPUTS_DOC="${PROJECT_SOURCE_DIR}/docs/outputs.md")
target_compile_definitions(experiment_summary_test PRIVATE
  HPOMDP_OUTPUTS_DOC="${PROJECT_SOURCE_DIR}/docs/outputs.md")

# Behaviour identity (see golden_check.cmake): walled, 20 runs of both planners (about 21 s on 2
# threads in the release build, 13 s of it the hierarchical runs added to the direct ones checked
# before), and insertion, 10 runs of both planners (about 7 s). Labelled long, so the sanitizer
# pass skips them.
foreach(golden walled:20 insertion:10)
  string(REPLACE ":" ";" golden ${golden})
  list(GET golden 0 scenario)
  list(GET golden 1 runs)
  add_test(NAME ${scenario}_golden_outputs
    COMMAND ${CMAKE_COMMAND} -DTOOL=$<TARGET_FILE:hpomdp> -DSCENARIO=${scenario} -DRUNS=${runs}
      -DGOLDEN=${CMAKE_CURRENT_SOURCE_DIR}/golden/${scenario}_seed1
      -DOUT=${CMAKE_CURRENT_BINARY_DIR}/${scenario}_golden_outputs
      -P ${CMAKE_CURRENT_SOURCE_DIR}/golden_check.cmake)
  set_tests_properties(${scenario}_golden_outputs PROPERTIES LABELS long TIMEOUT 600)
endforeach()
# The closed loop's steady-state step, planner aside, allocates nothing (the counter is
# hpomdp::benchmarking's).
hpomdp_add_test(closed_loop_allocation_test SOURCES closed_loop_allocation_test.cc
  LIBS hpomdp::diagrams hpomdp::benchmarking)
# The hierarchical planner on walled (a few plans, about 10 s in the release build).
hpomdp_add_test(hierarchical_planner_test SOURCES hierarchical_planner_test.cc
  LIBS hpomdp::diagrams)
# The tool's outputs when it is interrupted or given a used folder (child processes of hpomdp;
# a few runs of the direct planner, about 10 s in the release build).
hpomdp_add_test(run_outputs_test SOURCES run_outputs_test.cc LIBS nlohmann_json::nlohmann_json)
target_compile_definitions(run_outputs_test PRIVATE HPOMDP_TOOL="$<TARGET_FILE:hpomdp>"
  HPOMDP_GOLDEN="${CMAKE_CURRENT_SOURCE_DIR}/golden/walled_seed1")
add_dependencies(run_outputs_test hpomdp)
# The command line's errors, help, version and progress lines (child processes of hpomdp; about
# 5 s in the release build).
hpomdp_add_test(hpomdp_cli_test SOURCES hpomdp_cli_test.cc)
target_compile_definitions(hpomdp_cli_test PRIVATE HPOMDP_TOOL="$<TARGET_FILE:hpomdp>"
  HPOMDP_VERSION="${PROJECT_VERSION}")
add_dependencies(hpomdp_cli_test hpomdp)
hpomdp_add_test(run_progress_test SOURCES run_progress_test.cc LIBS hpomdp::diagrams)
# Plan times on 1 and 2 threads agree (the one wall-clock comparison; see the test's comment):
# 8 runs of the direct planner, about 15 s in the release build on an idle machine. Long and
# alone, so that neither the sanitizers nor another test skew it.
# (One CTest test for the one gtest, so that it can carry RUN_SERIAL.)
add_executable(plan_time_threads_test plan_time_threads_test.cc)
target_include_directories(plan_time_threads_test PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(plan_time_threads_test PRIVATE hpomdp::diagrams GTest::gtest
  GTest::gtest_main hpomdp_options)
add_test(NAME PlanTimeThreadsTest COMMAND plan_time_threads_test)
set_tests_properties(PlanTimeThreadsTest PROPERTIES LABELS long RUN_SERIAL TRUE TIMEOUT 600)
# The SVG figure's layout, and that rsvg-convert (librsvg2-bin) renders it to a non-blank PNG.
hpomdp_add_test(svg_figure_test SOURCES svg_figure_test.cc LIBS hpomdp::diagrams)
# Faults in the closed loop (docs/faults.md): dropout, kidnapping, failed solves; a few runs each.
hpomdp_add_test(fault_test SOURCES fault_test.cc LIBS hpomdp::diagrams)
# Many-seed fault sweeps (dropout length, model mismatch): 8 tests of 10 runs, labelled long.
hpomdp_add_test(fault_long_test SOURCES fault_long_test.cc LIBS hpomdp::diagrams LABELS long)
# Scenario files: errors, the shipped walled files against the compiled scenario, the round trip.
hpomdp_add_test(scenario_file_test SOURCES scenario_file_test.cc LIBS hpomdp::diagrams
  nlohmann_json::nlohmann_json)
# Scenario fields the closed loop uses: mixture start, drawn true start, region-mass estimators,
# plant walls apart from the estimator's limits.
hpomdp_add_test(scenario_start_test SOURCES scenario_start_test.cc LIBS hpomdp::diagrams)
# The insertion scenario's closed loop with the Bullet scene as the plant.
hpomdp_add_test(insertion_loop_test SOURCES insertion_loop_test.cc LIBS hpomdp::diagrams)
# Ten hierarchical insertion runs on two threads (about 40 s of CPU): labelled long.
hpomdp_add_test(insertion_experiment_test SOURCES insertion_experiment_test.cc
  LIBS hpomdp::diagrams LABELS long)
# Runs over MPI ranks (docs/scaling.md). The message a rank sends, the runs a rank holds, and the
# one-process transport of a build without MPI: plain unit tests, no launch.
hpomdp_add_test(mpi_run_message_test SOURCES mpi_run_message_test.cc LIBS hpomdp::diagrams
  nlohmann_json::nlohmann_json)
hpomdp_add_test(mpi_rank_share_test SOURCES mpi_rank_share_test.cc LIBS hpomdp::diagrams)
hpomdp_add_test(mpi_local_transport_test SOURCES mpi_local_transport_test.cc
  ${PROJECT_SOURCE_DIR}/diagrams/run_distribution.cc
  ${PROJECT_SOURCE_DIR}/diagrams/run_distribution_local.cc LIBS hpomdp::diagrams)
# `mpirun --oversubscribe -n 2` and `-n 3` of the tool (6 runs of the golden experiment each, 3
# runs of both planners, and two fault-injected runs; about two minutes in the release build on
# the loaded 2-core machine). Label `mpi`, for the sanitizer
# pass to exclude (docs/scaling.md): its ranks are instrumented hpomdp processes started by mpirun,
# whose Open MPI allocations LeakSanitizer would judge, and one test aborts a rank on purpose.
if(HPOMDP_WITH_MPI)
  hpomdp_add_test(mpi_runs_test SOURCES mpi_runs_test.cc LIBS nlohmann_json::nlohmann_json
    LABELS mpi)
  target_compile_definitions(mpi_runs_test PRIVATE HPOMDP_TOOL="$<TARGET_FILE:hpomdp>"
    HPOMDP_MPIEXEC="${MPIEXEC_EXECUTABLE}"
    HPOMDP_GOLDEN="${CMAKE_CURRENT_SOURCE_DIR}/golden/walled_seed1")
  add_dependencies(mpi_runs_test hpomdp)
endif()
