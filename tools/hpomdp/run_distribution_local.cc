// The one-process transport of a build without MPI (HPOMDP_WITH_MPI off): rank 0 of 1. A launch
// as one of several processes is refused, so that K copies never each write a whole experiment.
#include <stdexcept>
#include <string>

#include "tools/hpomdp/run_distribution.h"

namespace hpomdp {

RunDistribution::RunDistribution() {
  const int launched = LaunchSize();
  if (launched > 1) {
    throw std::invalid_argument(
        "launched as one of " + std::to_string(launched) +
        " processes (mpirun or srun), but this hpomdp was built without MPI "
        "(HPOMDP_WITH_MPI=OFF or no MPI found): it cannot share the runs. Build it with "
        "libopenmpi-dev installed (docs/scaling.md), or run one process");
  }
}

RunDistribution::~RunDistribution() = default;

bool RunDistribution::Agree(bool ok) { return ok; }

void RunDistribution::Send(Tag, const std::string&) {
  throw std::logic_error("RunDistribution::Send: one process has no rank to send to");
}

bool RunDistribution::Receive(Message*) { return false; }

void RunDistribution::Abort(int status) { std::exit(status); }

}  // namespace hpomdp
