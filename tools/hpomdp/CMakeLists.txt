# The hpomdp command-line tool. Its sources and headers are the tool's own: they are included as
# "tools/hpomdp/x.h" from the source root, are never installed, and the installed package does not
# export them. hpomdp_tool is the tool minus main() and the MPI transport, for the tool's tests.
add_library(hpomdp_tool STATIC
  distributed_runs.cc
  insertion_figure.cc
  interrupt.cc
  output_folder.cc
  run_distribution.cc
  run_message.cc
  run_figure.cc
  run_progress.cc
  svg_figure.cc)
target_include_directories(hpomdp_tool PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(hpomdp_tool PUBLIC hpomdp::experiments Threads::Threads
  PRIVATE nlohmann_json::nlohmann_json hpomdp_options)

# The runs over MPI ranks (docs/scaling.md) are the tool's, not the library's: the installed
# package does not depend on MPI. Without HPOMDP_WITH_MPI, run_distribution_local.cc is the
# one-process transport.
if(HPOMDP_WITH_MPI)
  set(hpomdp_transport run_distribution_mpi.cc)
else()
  set(hpomdp_transport run_distribution_local.cc)
endif()
add_executable(hpomdp hpomdp_main.cc ${hpomdp_transport})
target_link_libraries(hpomdp PRIVATE hpomdp_tool nlohmann_json::nlohmann_json CLI11::CLI11
  Threads::Threads hpomdp_options)
if(HPOMDP_WITH_MPI)
  target_link_libraries(hpomdp PRIVATE MPI::MPI_CXX)
endif()
install(TARGETS hpomdp RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
