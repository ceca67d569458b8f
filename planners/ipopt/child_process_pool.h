#pragma once

/// @file
/// Internal to hpomdp::planners (the direct planner's solver workers); not installed.

#include <sys/types.h>

#include <functional>
#include <mutex>
#include <string>
#include <vector>

namespace hpomdp {

/// Worker processes forked from this one, each answering requests with one fixed function.
///
/// A worker starts as a copy of this process's memory at its fork, with only the calling thread,
/// so `serve` sees the objects it captured exactly as they were then; it must capture only objects
/// that do not change afterwards (DirectPlanner's immutable problem). Call sends a request to an
/// idle worker, forking a new one when none is idle, and blocks the calling thread until the answer
/// comes back; other threads go on, and several threads may Call at once, each with its own worker.
/// Workers stay for later calls (a fork and the first use of its copied memory cost milliseconds on
/// a virtual machine) and end when the pool is destroyed, or when this process ends.
///
/// A worker closes every file descriptor but its own socket and 0-2, drops its copy of the output
/// this process had buffered for stdout (the parent writes it: a flush in the worker would print
/// it twice), and never runs destructors or atexit handlers (it ends with _exit).
///
/// Used by DirectPlanner to run an Ipopt solve beside another one: Ipopt 3.11's MUMPS keeps
/// process-wide state, and a worker process has its own.
class ChildProcessPool {
 public:
  /// Maps a request to its answer in a worker; an exception it throws comes back to Call.
  using Serve = std::function<std::string(const std::string& request)>;

  explicit ChildProcessPool(Serve serve);
  /// Ends the workers (each sees its socket close and exits) and waits for them.
  ~ChildProcessPool();
  ChildProcessPool(const ChildProcessPool&) = delete;
  ChildProcessPool& operator=(const ChildProcessPool&) = delete;

  /// The answer of `serve` to `request`, computed in a worker. When a worker has to be forked,
  /// `before_fork` runs just before the fork and `after_fork` just after it, in this process (to
  /// hold a lock so that the worker starts from a consistent copy). Throws std::runtime_error with
  /// the message of an exception `serve` threw (the worker stays), and when the socket pair or the
  /// fork fails or a worker dies without answering (naming its signal or exit status; the worker
  /// is removed).
  std::string Call(const std::string& request, const std::function<void()>& before_fork = {},
                   const std::function<void()>& after_fork = {});

  /// Workers alive (busy or idle).
  int size() const;

  /// False in builds with AddressSanitizer or ThreadSanitizer: GCC 12's sanitizer runtimes do not
  /// lock their allocator around fork, so a worker forked while another thread of this process
  /// is allocating can deadlock in its first allocation (seen: a worker waiting forever on the
  /// allocator's mutex). glibc's malloc resets its locks in the child, so release builds are
  /// safe. DirectPlannerProcess::kAuto forks only where this is true.
  static constexpr bool ForkIsSafeBesideOtherThreads() {
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
    return false;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer)
    return false;
#else
    return true;
#endif
#else
    return true;
#endif
  }

 private:
  struct Worker {
    pid_t pid = -1;
    int fd = -1;  // this process's end of the worker's socket pair
    bool busy = false;
  };

  // An idle worker marked busy, or a new one forked for the call: its index in workers_ and its
  // socket.
  struct Acquired {
    std::size_t index;
    int fd;
  };
  Acquired Acquire(const std::function<void()>& before_fork,
                   const std::function<void()>& after_fork);
  // Removes a worker that failed (closes its socket, reaps it) and says how it ended.
  std::string Remove(std::size_t index);

  Serve serve_;
  mutable std::mutex mutex_;  // guards workers_ (indices stay valid: workers are only appended,
                              // and a removed one is marked pid -1, its slot reused)
  std::vector<Worker> workers_;
};

}  // namespace hpomdp
