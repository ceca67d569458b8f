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

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

# ---- dependencies (all from Debian packages; see scripts/install-deps.sh) ----
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(SUNDIALS 6 REQUIRED COMPONENTS cvode)
find_package(PkgConfig REQUIRED)
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)
pkg_check_modules(BULLET REQUIRED IMPORTED_TARGET bullet-float64)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Threads REQUIRED)
if(HPOMDP_BUILD_TESTS)
  find_package(GTest REQUIRED)
endif()
if(HPOMDP_BUILD_BENCH)
  find_package(benchmark REQUIRED)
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

# hpomdp_add_library(NAME SOURCES... DEPS...) makes hpomdp_NAME (alias hpomdp::NAME),
# rooted at the project root for includes ("framework/system.h").
function(hpomdp_add_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;PUBLIC_DEPS;PRIVATE_DEPS" ${ARGN})
  add_library(hpomdp_${name} ${ARG_SOURCES})
  add_library(hpomdp::${name} ALIAS hpomdp_${name})
  set_target_properties(hpomdp_${name} PROPERTIES EXPORT_NAME ${name}
    OUTPUT_NAME hpomdp_${name})
  target_include_directories(hpomdp_${name} PUBLIC
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/hpomdp>)
  target_link_libraries(hpomdp_${name} PUBLIC ${ARG_PUBLIC_DEPS}
    PRIVATE ${ARG_PRIVATE_DEPS} $<BUILD_INTERFACE:hpomdp_options>)
  install(TARGETS hpomdp_${name} EXPORT hpomdpTargets
    ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
    LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
  install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/
    DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/hpomdp/${name}
    FILES_MATCHING PATTERN "*.h")
endfunction()

add_subdirectory(framework)
add_subdirectory(systems)
add_subdirectory(estimators)
add_subdirectory(planners)
add_subdirectory(diagrams)

if(HPOMDP_BUILD_TESTS)
  enable_testing()
  include(GoogleTest)
  add_subdirectory(tests)
endif()
if(HPOMDP_BUILD_BENCH)
  add_subdirectory(bench)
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
