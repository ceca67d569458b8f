#pragma once

// The planners' tests and benchmarks use the same walled model as the
// estimators' tests (the paper's wall dynamics, contact readings).
#include "tests/estimators/walled_domain.h"

namespace hpomdp {
using testing::MakeWalledModel;
}  // namespace hpomdp
