# The hpomdp tool: run as a child process (its command line, outputs, interruption, MPI ranks) and
# its own parts (hpomdp_tool: progress, figures, the run message, the one-process transport).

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
# The tool's outputs when it is interrupted or given a used folder (child processes of hpomdp;
# a few runs of the direct planner, about 10 s in the release build).
hpomdp_add_test(run_outputs_test SOURCES run_outputs_test.cc LIBS nlohmann_json::nlohmann_json)
target_compile_definitions(run_outputs_test PRIVATE HPOMDP_TOOL="$<TARGET_FILE:hpomdp>"
  HPOMDP_GOLDEN="${CMAKE_CURRENT_SOURCE_DIR}/golden/walled_seed1"
  HPOMDP_SCENARIOS="${PROJECT_SOURCE_DIR}/scenarios")
add_dependencies(run_outputs_test hpomdp)
# The command line's errors, help, version and progress lines (child processes of hpomdp; about
# 5 s in the release build).
hpomdp_add_test(hpomdp_cli_test SOURCES hpomdp_cli_test.cc LIBS nlohmann_json::nlohmann_json)
target_compile_definitions(hpomdp_cli_test PRIVATE HPOMDP_TOOL="$<TARGET_FILE:hpomdp>"
  HPOMDP_VERSION="${PROJECT_VERSION}" HPOMDP_README="${PROJECT_SOURCE_DIR}/README.md")
add_dependencies(hpomdp_cli_test hpomdp)
hpomdp_add_test(run_progress_test SOURCES run_progress_test.cc LIBS hpomdp_tool)
# What the output folder lets the tool write and delete (files in a temporary folder).
hpomdp_add_test(output_folder_test SOURCES output_folder_test.cc LIBS hpomdp_tool)
# The SVG figure's layout, and that rsvg-convert (librsvg2-bin) renders it to a non-blank PNG.
hpomdp_add_test(svg_figure_test SOURCES svg_figure_test.cc LIBS hpomdp_tool)
# Runs over MPI ranks (docs/scaling.md). The message a rank sends and the one-process transport of
# a build without MPI: plain unit tests, no launch.
hpomdp_add_test(mpi_run_message_test SOURCES mpi_run_message_test.cc LIBS hpomdp_tool
  nlohmann_json::nlohmann_json)
hpomdp_add_test(mpi_local_transport_test SOURCES mpi_local_transport_test.cc
  ${PROJECT_SOURCE_DIR}/tools/hpomdp/run_distribution_local.cc LIBS hpomdp_tool)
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
# check accepts exactly what plan can do: every accepted shipped and test scenario plans, and a
# file past a limit is refused alike by check, plan and run (child processes of hpomdp). With the
# direct planner about 6 s in the release build; with the hierarchical one about 14 s on an idle
# machine but minutes on a loaded one. Both are labelled long: the sanitizer pass would plan every
# scenario again in an instrumented tool for little more than the release pass shows (the loader's
# refusals are also in scenario_file_test, which both passes run).
foreach(variant direct:check_plans_test hierarchical:check_plans_long_test)
  string(REPLACE ":" ";" variant ${variant})
  list(GET variant 0 planner)
  list(GET variant 1 name)
  if(planner STREQUAL hierarchical)
    hpomdp_add_test(${name} SOURCES check_plans_test.cc LABELS long)
    target_compile_definitions(${name} PRIVATE HPOMDP_LIMITS_TEST=0)
  else()
    hpomdp_add_test(${name} SOURCES check_plans_test.cc LABELS long)
    target_compile_definitions(${name} PRIVATE HPOMDP_LIMITS_TEST=1)
  endif()
  target_compile_definitions(${name} PRIVATE HPOMDP_TOOL="$<TARGET_FILE:hpomdp>"
    HPOMDP_SOURCE="${PROJECT_SOURCE_DIR}" HPOMDP_PLANNER="${planner}")
  add_dependencies(${name} hpomdp)
endforeach()
