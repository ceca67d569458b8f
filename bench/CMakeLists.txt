# hpomdp_add_benchmark(NAME SOURCES... LIBS...): a Google Benchmark program.
# Run them from a Release build: build/bench/<name>.
function(hpomdp_add_benchmark name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} benchmark::benchmark
    hpomdp_options)
endfunction()

foreach(dir framework systems estimators planners diagrams experiments tools/hpomdp)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
