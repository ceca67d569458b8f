# experiments: an episode's step loop, the experiment runner over seeds and threads, its summary.
hpomdp_add_library(experiments
  SOURCES
    episode.cc
    experiment.cc
    experiment_summary.cc
    version.cc
  PUBLIC_DEPS hpomdp::diagrams hpomdp::scenario hpomdp::planners hpomdp::estimators
    hpomdp::systems hpomdp::framework
  PRIVATE_DEPS nlohmann_json::nlohmann_json Threads::Threads)
set_source_files_properties(version.cc PROPERTIES
  COMPILE_DEFINITIONS HPOMDP_VERSION="${PROJECT_VERSION}")
