# Behaviour identity: runs `hpomdp run SCENARIO --planner both --runs RUNS --seed 1 --threads 2` and
# compares its outputs with the committed ones in GOLDEN: every CSV log and SVG figure byte for
# byte, and summary.json with the timing fields (plan_time_s, total_time_s, and the run records'
# times) and the command line removed. A refactoring must pass this unchanged; a change that is
# meant to change results regenerates the folder in the same commit and says why (the command is
# the one above with --out GOLDEN --no-progress).
#   cmake -DTOOL=<hpomdp> -DSCENARIO=<name> -DRUNS=<n> -DGOLDEN=<dir> -DOUT=<dir> -P golden_check.cmake
foreach(var TOOL SCENARIO RUNS GOLDEN OUT)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "golden_check: -D${var}=... is required")
  endif()
endforeach()

file(REMOVE_RECURSE ${OUT})
execute_process(COMMAND ${TOOL} run ${SCENARIO} --planner both --runs ${RUNS} --seed 1 --threads 2
  --out ${OUT} --no-progress
  RESULT_VARIABLE status OUTPUT_QUIET)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "golden_check: hpomdp run exited with ${status}")
endif()

file(GLOB expected RELATIVE ${GOLDEN} ${GOLDEN}/*.csv ${GOLDEN}/*.svg)
file(GLOB actual RELATIVE ${OUT} ${OUT}/*.csv ${OUT}/*.svg)
list(SORT expected)
list(SORT actual)
if(NOT expected STREQUAL actual)
  message(FATAL_ERROR "golden_check: the files differ: expected ${expected}, got ${actual}")
endif()
set(failures "")
foreach(file IN LISTS expected)
  execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files ${GOLDEN}/${file} ${OUT}/${file}
    RESULT_VARIABLE differs)
  if(differs)
    list(APPEND failures ${file})
  endif()
endforeach()

# summary.json without the fields that time the work (and the command line, which names the
# output folder).
function(strip_timing path result)
  file(READ ${path} json)
  string(JSON json REMOVE "${json}" command_line)
  string(JSON count LENGTH "${json}" planners)
  math(EXPR last "${count} - 1")
  foreach(i RANGE ${last})
    string(JSON planner MEMBER "${json}" planners ${i})
    foreach(field plan_time_s total_time_s)
      string(JSON json REMOVE "${json}" planners ${planner} ${field})
    endforeach()
    string(JSON runs LENGTH "${json}" planners ${planner} run_records)
    math(EXPR last_run "${runs} - 1")
    foreach(r RANGE ${last_run})
      foreach(field first_plan_time_s total_plan_time_s plan_times_s plan_cpu_times_s wall_time_s)
        string(JSON json REMOVE "${json}" planners ${planner} run_records ${r} ${field})
      endforeach()
    endforeach()
  endforeach()
  set(${result} "${json}" PARENT_SCOPE)
endfunction()
strip_timing(${GOLDEN}/summary.json expected_summary)
strip_timing(${OUT}/summary.json actual_summary)
if(NOT expected_summary STREQUAL actual_summary)
  list(APPEND failures summary.json)
endif()

if(failures)
  message(FATAL_ERROR "golden_check: outputs differ from ${GOLDEN}: ${failures}")
endif()
list(LENGTH expected count)
message(STATUS "golden_check: ${count} CSV logs and figures and summary.json match ${GOLDEN}")
