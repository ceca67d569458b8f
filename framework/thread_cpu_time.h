#pragma once

namespace hpomdp {

/// CPU time of the calling thread (s; CLOCK_THREAD_CPUTIME_ID): what a measurement of the thread's
/// own work uses, unlike wall time, which a wait or another program's use of the core inflates.
double ThreadCpuSeconds();

}  // namespace hpomdp
