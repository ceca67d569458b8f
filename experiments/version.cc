#include "hpomdp/experiments/version.h"

namespace hpomdp {

const char* Version() { return HPOMDP_VERSION; }

}  // namespace hpomdp
