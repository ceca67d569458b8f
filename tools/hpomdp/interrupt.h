#pragma once

#include <atomic>

namespace hpomdp {

/// Catches SIGINT, SIGTERM and SIGHUP (a closed terminal, a dropped ssh connection) while it
/// lives, so that a program can stop its work cleanly and still write what it has: the first of
/// them sets requested() (the experiment's stop flag, ExperimentOptions::stop); a later one only
/// says on stderr that the program is finishing its writing and will exit, so that a second
/// Ctrl-C never leaves a folder without its summary (SIGKILL still ends the process at once). The
/// previous handlers are restored on destruction. One at a time per process (signal handlers are
/// process-wide); a second one throws std::logic_error.
class InterruptCatcher {
 public:
  InterruptCatcher();
  ~InterruptCatcher();
  InterruptCatcher(const InterruptCatcher&) = delete;
  InterruptCatcher& operator=(const InterruptCatcher&) = delete;

  /// True once a signal came.
  const std::atomic<bool>& requested() const;
  /// The first signal that came (SIGINT, SIGTERM or SIGHUP), 0 if none.
  int signal() const;
  /// "SIGINT", "SIGTERM", "SIGHUP", or "" if none came.
  const char* signal_name() const;
  /// The shell's status for a process ended by the signal: 128 + signal (130 for SIGINT, 143
  /// for SIGTERM, 129 for SIGHUP).
  int exit_status() const { return 128 + signal(); }
};

}  // namespace hpomdp
