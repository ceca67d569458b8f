cmake_minimum_required(VERSION 3.22)
project(hpomdp VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(HPOMDP_WERROR "Treat compiler warnings as errors (CI)" OFF)
option(HPOMDP_SANITIZE "Build with AddressSanitizer and UBSan" OFF)
option(HPOMDP_BUILD_TESTS "Build the GoogleTest suites" ON)
option(HPOMDP_BUILD_BENCH "Build the Google Benchmark programs" ON)
# The libFuzzer targets (tests/fuzz, clang only): scripts/fuzz.sh turns this on in a build of its
# own (build/fuzz); every hpomdp library is then instrumented for coverage and ASan/UBSan.
option(HPOMDP_BUILD_FUZZERS "Build the libFuzzer targets (clang; scripts/fuzz.sh)" OFF)

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

# ---- dependencies (all from Debian packages; see scripts/install-deps.sh) ----
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(SUNDIALS 6 REQUIRED COMPONENTS cvode)
find_package(PkgConfig REQUIRED)
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)
# Bullet (the insertion scene) is in the install list and is found by the target that uses it.
find_package(yaml-cpp REQUIRED)  # scenario files (scenario/scenario_file.h)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Threads REQUIRED)
find_package(Pagmo REQUIRED)
# MPI (Debian's Open MPI: libopenmpi-dev, openmpi-bin): `mpirun -n K hpomdp run ...` shares the
# runs over K processes (docs/scaling.md). Without it the tool runs on one process and refuses a
# launch with K > 1 (tools/hpomdp/run_distribution_local.cc).
find_package(MPI COMPONENTS CXX QUIET)
option(HPOMDP_WITH_MPI "Share an experiment's runs over MPI ranks (default: on when MPI is found)"
  ${MPI_CXX_FOUND})
if(HPOMDP_WITH_MPI AND NOT MPI_CXX_FOUND)
  find_package(MPI REQUIRED COMPONENTS CXX)
endif()
if(HPOMDP_BUILD_TESTS)
  find_package(GTest REQUIRED)
endif()
if(HPOMDP_BUILD_BENCH OR HPOMDP_BUILD_TESTS)
  # The benches, and the tests' allocation counter (hpomdp::benchmarking), need it.
  find_package(benchmark REQUIRED)
else()
  find_package(benchmark QUIET)
endif()
# hpomdp::benchmarking (framework/benchmarking) is built, installed and exported whenever Google
# Benchmark is found, benches or not.
if(benchmark_FOUND)
  set(HPOMDP_HAVE_BENCHMARKING ON)
else()
  set(HPOMDP_HAVE_BENCHMARKING OFF)
endif()

# ---- common compile options, applied to every hpomdp target ----
add_library(hpomdp_options INTERFACE)
target_compile_options(hpomdp_options INTERFACE -Wall -Wextra -Wpedantic -Wshadow
  -Wnon-virtual-dtor -Wold-style-cast -Wno-old-style-cast)
if(HPOMDP_WERROR)
  target_compile_options(hpomdp_options INTERFACE -Werror)
endif()
if(HPOMDP_SANITIZE)
  target_compile_options(hpomdp_options INTERFACE -fsanitize=address,undefined
    -fno-sanitize-recover=all -fno-omit-frame-pointer)
  target_link_options(hpomdp_options INTERFACE -fsanitize=address,undefined)
endif()
if(HPOMDP_BUILD_FUZZERS)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "HPOMDP_BUILD_FUZZERS needs clang (libFuzzer); CMAKE_CXX_COMPILER is "
      "${CMAKE_CXX_COMPILER_ID}. Use scripts/fuzz.sh.")
  endif()
  # Libraries get coverage instrumentation without libFuzzer's main; the fuzz targets link it.
  target_compile_options(hpomdp_options INTERFACE -fsanitize=fuzzer-no-link,address,undefined
    -fno-sanitize-recover=all -fno-omit-frame-pointer)
  target_link_options(hpomdp_options INTERFACE -fsanitize=address,undefined)
endif()

# One include root, in-tree and installed alike: "hpomdp/<folder>/x.h". In the build tree
# include/hpomdp/<folder> links to the source folder, so only the prefixed form resolves.
set(HPOMDP_INCLUDE_ROOT ${PROJECT_BINARY_DIR}/include)
file(MAKE_DIRECTORY ${HPOMDP_INCLUDE_ROOT}/hpomdp)
foreach(folder framework systems estimators planners scenario diagrams experiments)
  if(NOT EXISTS ${HPOMDP_INCLUDE_ROOT}/hpomdp/${folder})
    file(CREATE_LINK ${PROJECT_SOURCE_DIR}/${folder} ${HPOMDP_INCLUDE_ROOT}/hpomdp/${folder} SYMBOLIC)
  endif()
endforeach()

# hpomdp_add_library(NAME SOURCES... PUBLIC_DEPS... PRIVATE_DEPS... [EXCLUDE_DIRS...]
#                     [INCLUDE_SUBDIR dir]) makes hpomdp_NAME (alias hpomdp::NAME) from the sources
# of the calling folder, installing its headers (subfolders too, but EXCLUDE_DIRS: subfolders of
# targets of their own, or internal to this one) under include/hpomdp/NAME, or
# include/hpomdp/INCLUDE_SUBDIR when given.
function(hpomdp_add_library name)
  cmake_parse_arguments(ARG "" "INCLUDE_SUBDIR" "SOURCES;PUBLIC_DEPS;PRIVATE_DEPS;EXCLUDE_DIRS"
    ${ARGN})
  if(NOT ARG_INCLUDE_SUBDIR)
    set(ARG_INCLUDE_SUBDIR ${name})
  endif()
  set(excluded)
  foreach(dir ${ARG_EXCLUDE_DIRS})
    list(APPEND excluded PATTERN ${dir} EXCLUDE)
  endforeach()
  add_library(hpomdp_${name} ${ARG_SOURCES})
  add_library(hpomdp::${name} ALIAS hpomdp_${name})
  set_target_properties(hpomdp_${name} PROPERTIES EXPORT_NAME ${name}
    OUTPUT_NAME hpomdp_${name})
  target_include_directories(hpomdp_${name} PUBLIC
    $<BUILD_INTERFACE:${HPOMDP_INCLUDE_ROOT}>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_link_libraries(hpomdp_${name} PUBLIC ${ARG_PUBLIC_DEPS}
    PRIVATE ${ARG_PRIVATE_DEPS} $<BUILD_INTERFACE:hpomdp_options>)
  install(TARGETS hpomdp_${name} EXPORT hpomdpTargets
    ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
    LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
  install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/
    DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/hpomdp/${ARG_INCLUDE_SUBDIR}
    FILES_MATCHING PATTERN "*.h" ${excluded})
endfunction()

add_subdirectory(framework)
add_subdirectory(systems)
add_subdirectory(estimators)
add_subdirectory(planners)
add_subdirectory(scenario)
add_subdirectory(diagrams)
add_subdirectory(experiments)
# The hpomdp tool: its own sources and headers, never installed as headers (tools/hpomdp/).
add_subdirectory(tools/hpomdp)

if(HPOMDP_BUILD_TESTS)
  enable_testing()
  include(GoogleTest)
  add_subdirectory(tests)
endif()
if(HPOMDP_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(HPOMDP_BUILD_FUZZERS)
  add_subdirectory(tests/fuzz)
endif()

# ---- the exported CMake package: find_package(hpomdp) ----
if(TARGET hpomdp_framework)
install(EXPORT hpomdpTargets NAMESPACE hpomdp::
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/hpomdp)
configure_package_config_file(cmake/hpomdpConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/hpomdpConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/hpomdp)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/hpomdpConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/hpomdpConfig.cmake
  ${CMAKE_CURRENT_BINARY_DIR}/hpomdpConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/hpomdp)
endif()
