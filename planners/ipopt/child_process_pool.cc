#include "hpomdp/planners/ipopt/child_process_pool.h"

#include <fcntl.h>
#include <signal.h>
#include <stdio.h>
#include <stdio_ext.h>
#include <string.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdint>
#include <stdexcept>
#include <system_error>

namespace hpomdp {

namespace {

// A message on a worker's socket: a tag byte, the payload's size (8 bytes), the payload. A
// request's tag is kValue; an answer's is kValue (serve's answer) or kError (its exception's
// message).
constexpr char kValue = 'v';
constexpr char kError = 'e';
// The worker's socket after it has closed everything else.
constexpr int kWorkerFd = 3;

std::string ErrnoText() { return std::system_category().message(errno); }

bool SendAll(int fd, const char* data, std::size_t size) {
  while (size > 0) {
    // MSG_NOSIGNAL: a peer that is gone gives EPIPE, not a SIGPIPE that would end this process.
    const ssize_t n = send(fd, data, size, MSG_NOSIGNAL);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    data += n;
    size -= static_cast<std::size_t>(n);
  }
  return true;
}

bool ReceiveAll(int fd, char* data, std::size_t size) {
  while (size > 0) {
    const ssize_t n = recv(fd, data, size, 0);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;  // end of file: the peer is gone
    data += n;
    size -= static_cast<std::size_t>(n);
  }
  return true;
}

bool SendMessage(int fd, char tag, const std::string& payload) {
  const std::uint64_t size = payload.size();
  return SendAll(fd, &tag, 1) && SendAll(fd, reinterpret_cast<const char*>(&size), sizeof size) &&
         SendAll(fd, payload.data(), payload.size());
}

bool ReceiveMessage(int fd, char* tag, std::string* payload) {
  std::uint64_t size = 0;
  if (!ReceiveAll(fd, tag, 1) || !ReceiveAll(fd, reinterpret_cast<char*>(&size), sizeof size)) {
    return false;
  }
  payload->resize(size);
  return ReceiveAll(fd, payload->data(), size);
}

// Leaves the worker only its socket (as kWorkerFd) and 0-2: a copy of another worker's socket
// would keep that worker from seeing its end when the pool closes it.
void KeepOnly(int fd) {
  if (fd != kWorkerFd) {
    dup2(fd, kWorkerFd);  // dup2 clears close-on-exec, which the worker does not need
    close(fd);
  }
  if (close_range(kWorkerFd + 1, ~0U, 0) != 0) {
    for (int other = kWorkerFd + 1; other < 65536; ++other) close(other);
  }
}

[[noreturn]] void WorkerMain(int fd, const ChildProcessPool::Serve& serve) {
  // Output this process had buffered but not yet written is the parent's to write.
  __fpurge(stdout);
  KeepOnly(fd);
  char tag = 0;
  std::string request;
  while (ReceiveMessage(kWorkerFd, &tag, &request)) {
    char answer_tag = kValue;
    std::string answer;
    try {
      answer = serve(request);
    } catch (const std::exception& e) {
      answer_tag = kError;
      answer = e.what();
    } catch (...) {
      answer_tag = kError;
      answer = "unknown exception";
    }
    if (!SendMessage(kWorkerFd, answer_tag, answer)) _exit(3);
  }
  _exit(0);  // the pool closed the socket (or this process's parent ended)
}

std::string Describe(int status) {
  if (WIFSIGNALED(status)) {
    const char* name = sigabbrev_np(WTERMSIG(status));
    return "was killed by signal " + std::to_string(WTERMSIG(status)) +
           (name ? std::string(" (SIG") + name + ")" : std::string());
  }
  if (WIFEXITED(status)) return "exited with status " + std::to_string(WEXITSTATUS(status));
  return "ended with wait status " + std::to_string(status);
}

int Reap(pid_t pid) {
  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  return status;
}

}  // namespace

ChildProcessPool::ChildProcessPool(Serve serve) : serve_(std::move(serve)) {}

ChildProcessPool::~ChildProcessPool() {
  for (const Worker& w : workers_) {
    if (w.pid > 0) close(w.fd);
  }
  for (const Worker& w : workers_) {
    if (w.pid > 0) Reap(w.pid);
  }
}

int ChildProcessPool::size() const {
  const std::lock_guard<std::mutex> guard(mutex_);
  int alive = 0;
  for (const Worker& w : workers_) alive += w.pid > 0;
  return alive;
}

ChildProcessPool::Acquired ChildProcessPool::Acquire(const std::function<void()>& before_fork,
                                                     const std::function<void()>& after_fork) {
  const std::lock_guard<std::mutex> guard(mutex_);
  std::size_t slot = workers_.size();
  for (std::size_t i = 0; i < workers_.size(); ++i) {
    if (workers_[i].pid > 0 && !workers_[i].busy) {
      workers_[i].busy = true;
      return {i, workers_[i].fd};
    }
    if (workers_[i].pid <= 0) slot = i;
  }
  int fds[2];
  if (socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, fds) != 0) {
    throw std::runtime_error("ChildProcessPool: socketpair failed: " + ErrnoText());
  }
  if (before_fork) before_fork();
  const pid_t pid = fork();
  if (pid == 0) WorkerMain(fds[1], serve_);
  const int fork_errno = errno;
  if (after_fork) after_fork();
  close(fds[1]);
  if (pid < 0) {
    close(fds[0]);
    errno = fork_errno;
    throw std::runtime_error("ChildProcessPool: fork failed: " + ErrnoText());
  }
  if (slot == workers_.size()) workers_.emplace_back();
  workers_[slot] = Worker{pid, fds[0], /*busy=*/true};
  return {slot, fds[0]};
}

std::string ChildProcessPool::Remove(std::size_t index) {
  pid_t pid = -1;
  {
    const std::lock_guard<std::mutex> guard(mutex_);
    pid = workers_[index].pid;
    close(workers_[index].fd);
    workers_[index] = Worker{};
  }
  return Describe(Reap(pid));
}

std::string ChildProcessPool::Call(const std::string& request,
                                   const std::function<void()>& before_fork,
                                   const std::function<void()>& after_fork) {
  const auto [index, fd] = Acquire(before_fork, after_fork);
  char tag = 0;
  std::string answer;
  if (!SendMessage(fd, kValue, request) || !ReceiveMessage(fd, &tag, &answer)) {
    // A worker that cannot answer is ended (it may be alive, e.g. a send that failed).
    {
      const std::lock_guard<std::mutex> guard(mutex_);
      kill(workers_[index].pid, SIGKILL);
    }
    throw std::runtime_error("ChildProcessPool: a worker process " + Remove(index) +
                             " before it answered");
  }
  {
    const std::lock_guard<std::mutex> guard(mutex_);
    workers_[index].busy = false;
  }
  if (tag == kError) throw std::runtime_error(answer);
  return answer;
}

}  // namespace hpomdp
