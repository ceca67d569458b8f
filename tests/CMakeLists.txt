# hpomdp_add_test(NAME SOURCES... LIBS... [LABELS...]): one GoogleTest executable per class,
# registered with CTest test by test. LABELS long marks the many-seed statistical tests: the
# release build runs them, the sanitizer pass skips them (scripts/test.sh).
function(hpomdp_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  # Test helpers are included as "tests/<folder>/x.h".
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main
    hpomdp_options)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600 LABELS "${ARG_LABELS}")
endfunction()

foreach(dir framework systems estimators planners scenario diagrams experiments tools/hpomdp)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
