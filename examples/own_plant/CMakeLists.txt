# A user's own plant block (rail_plant.h) run by an installed hpomdp's closed loop from a scenario
# file (rail.yaml):
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=<hpomdp install prefix>
cmake_minimum_required(VERSION 3.22)
project(hpomdp_own_plant LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(hpomdp REQUIRED)

add_executable(own_plant main.cc)
target_link_libraries(own_plant PRIVATE hpomdp::experiments)
target_compile_definitions(own_plant PRIVATE
  OWN_PLANT_SCENARIO="${CMAKE_CURRENT_SOURCE_DIR}/rail.yaml")
