# libFuzzer targets, built only with HPOMDP_BUILD_FUZZERS (scripts/fuzz.sh: clang, a build
# directory of its own). The libraries are instrumented by hpomdp_options (fuzzer-no-link,
# address, undefined; see the top CMakeLists.txt); a fuzz target adds libFuzzer itself.
#
# hpomdp_add_fuzzer(NAME SOURCES... LIBS... CORPUS dir) makes the executable NAME from SOURCES
# linked to LIBS, adds it to the target hpomdp_fuzzers (what scripts/fuzz.sh builds) and writes
# <build>/fuzzers/NAME.txt: the executable's path on line 1 and the committed seed corpus (CORPUS,
# relative to the calling folder) on line 2. scripts/fuzz.sh runs every fuzzer listed there.
add_custom_target(hpomdp_fuzzers)
function(hpomdp_add_fuzzer name)
  cmake_parse_arguments(ARG "" "CORPUS" "SOURCES;LIBS" ${ARGN})
  if(NOT ARG_CORPUS)
    message(FATAL_ERROR "hpomdp_add_fuzzer(${name}): CORPUS (the seed corpus folder) is required")
  endif()
  get_filename_component(corpus ${ARG_CORPUS} ABSOLUTE BASE_DIR ${CMAKE_CURRENT_SOURCE_DIR})
  if(NOT IS_DIRECTORY ${corpus})
    message(FATAL_ERROR "hpomdp_add_fuzzer(${name}): CORPUS ${corpus} is not a folder")
  endif()
  add_executable(${name} ${ARG_SOURCES})
  # Test helpers are included as "tests/<folder>/x.h".
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} hpomdp_options)
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  add_dependencies(hpomdp_fuzzers ${name})
  file(GENERATE OUTPUT ${PROJECT_BINARY_DIR}/fuzzers/${name}.txt
    CONTENT "$<TARGET_FILE:${name}>\n${corpus}\n")
endfunction()

# The belief math alone: the sources of HybridBeliefUpdate and what it calls (Gaussian region
# masses, transition matrix, filter math, truncation, the hybrid model and guard sets, the
# Cholesky helper), without the blocks, the simulator and SUNDIALS. Linking hpomdp::estimators
# instead would build the whole framework and systems folders with the instrumentation, about
# four times the compile time of the fuzz stage on CI's two cores (docs/faults.md). A source that
# HybridBeliefUpdate starts to need and that is missing here fails the link, naming the symbol.
add_library(hpomdp_fuzz_belief_math STATIC
  ${PROJECT_SOURCE_DIR}/framework/math/cholesky.cc
  ${PROJECT_SOURCE_DIR}/systems/hybrid/guard_set.cc
  ${PROJECT_SOURCE_DIR}/systems/hybrid/hybrid_model.cc
  ${PROJECT_SOURCE_DIR}/estimators/normal_distribution.cc
  ${PROJECT_SOURCE_DIR}/estimators/hybrid_belief.cc
  ${PROJECT_SOURCE_DIR}/estimators/gaussian_region_mass.cc
  ${PROJECT_SOURCE_DIR}/estimators/gaussian_truncation.cc
  ${PROJECT_SOURCE_DIR}/estimators/mode_transition.cc
  ${PROJECT_SOURCE_DIR}/estimators/filter_math.cc
  ${PROJECT_SOURCE_DIR}/estimators/hybrid_belief_update.cc)
target_include_directories(hpomdp_fuzz_belief_math PUBLIC ${HPOMDP_INCLUDE_ROOT})
target_link_libraries(hpomdp_fuzz_belief_math PUBLIC Eigen3::Eigen PRIVATE hpomdp_options)

hpomdp_add_fuzzer(belief_update_fuzz SOURCES belief_update_fuzz.cc LIBS hpomdp_fuzz_belief_math
  CORPUS corpus/belief_update)

# The scenario loader alone (scenario/scenario_file.h): its sources, without the planners, the
# blocks' closed loop and the tool. It links hpomdp::estimators (and so the framework and systems):
# a file's estimator.kind is checked against the registry of estimator kinds
# (estimators/estimator_kinds.h), which makes the estimator blocks. Its seed corpus is a copy of the
# shipped scenarios/*.yaml.
add_library(hpomdp_fuzz_scenario_loader STATIC
  ${PROJECT_SOURCE_DIR}/scenario/yaml_field.cc
  ${PROJECT_SOURCE_DIR}/scenario/field_readers.cc
  ${PROJECT_SOURCE_DIR}/scenario/insertion_plant_format.cc
  ${PROJECT_SOURCE_DIR}/scenario/mode_fields.cc
  ${PROJECT_SOURCE_DIR}/scenario/planner_fields.cc
  ${PROJECT_SOURCE_DIR}/scenario/plant_fields.cc
  ${PROJECT_SOURCE_DIR}/scenario/plant_format.cc
  ${PROJECT_SOURCE_DIR}/scenario/region_mass_fields.cc
  ${PROJECT_SOURCE_DIR}/scenario/scenario_fields.cc
  ${PROJECT_SOURCE_DIR}/scenario/scenario_file.cc
  ${PROJECT_SOURCE_DIR}/scenario/scenario_regions.cc
  ${PROJECT_SOURCE_DIR}/scenario/scenario_start.cc
  ${PROJECT_SOURCE_DIR}/scenario/scenario_writer.cc
  ${PROJECT_SOURCE_DIR}/scenario/start_fields.cc)
target_include_directories(hpomdp_fuzz_scenario_loader PUBLIC ${HPOMDP_INCLUDE_ROOT})
target_link_libraries(hpomdp_fuzz_scenario_loader PUBLIC hpomdp::estimators yaml-cpp
  PRIVATE hpomdp_options)

hpomdp_add_fuzzer(scenario_loader_fuzz SOURCES scenario_loader_fuzz.cc
  LIBS hpomdp_fuzz_scenario_loader CORPUS corpus/scenario_loader)
