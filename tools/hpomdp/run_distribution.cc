#include "tools/hpomdp/run_distribution.h"

#include <cstdlib>
#include <initializer_list>

namespace hpomdp {

namespace {

// The first of `names` set in the environment, as a number; `fallback` when none is.
int FirstNumber(std::initializer_list<const char*> names, int fallback) {
  for (const char* name : names) {
    const char* value = std::getenv(name);
    if (value != nullptr && *value != '\0') return std::atoi(value);
  }
  return fallback;
}

}  // namespace

int LaunchSize() {
  return FirstNumber({"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "SLURM_STEP_NUM_TASKS"}, 1);
}

int LaunchRank() {
  return FirstNumber({"OMPI_COMM_WORLD_RANK", "PMI_RANK", "PMIX_RANK", "SLURM_PROCID"}, 0);
}

}  // namespace hpomdp
