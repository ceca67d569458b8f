# A project of a user's own that uses an installed hpomdp:
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=<hpomdp install prefix>
cmake_minimum_required(VERSION 3.22)
project(hpomdp_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(hpomdp REQUIRED)

add_executable(consumer main.cc)
target_link_libraries(consumer PRIVATE hpomdp::framework)
