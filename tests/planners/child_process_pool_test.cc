#include "hpomdp/planners/ipopt/child_process_pool.h"

#include <gtest/gtest.h>
#include <signal.h>
#include <stdio_ext.h>
#include <unistd.h>

#include <latch>
#include <stdexcept>
#include <string>
#include <thread>

namespace hpomdp {
namespace {

std::string Pid(const std::string&) { return std::to_string(getpid()); }

TEST(ChildProcessPool, AnswersFromAWorkerProcessThatStaysForLaterCalls) {
  ChildProcessPool pool(Pid);
  EXPECT_EQ(pool.size(), 0);  // nothing is forked before the first call
  const std::string first = pool.Call("");
  EXPECT_NE(first, std::to_string(getpid()));
  EXPECT_EQ(pool.Call(""), first);  // the same worker, kept
  EXPECT_EQ(pool.size(), 1);
}

// The worker's memory is a copy made at its fork: it sees the captured objects as they were
// then, and what it changes stays in it (its own counter goes on from call to call).
TEST(ChildProcessPool, WorkerSeesItsCopyOfTheCapturedObjects) {
  int counter = 41;
  ChildProcessPool pool([&counter](const std::string& request) {
    counter += std::stoi(request);
    return std::to_string(counter);
  });
  EXPECT_EQ(pool.Call("1"), "42");
  EXPECT_EQ(pool.Call("2"), "44");
  EXPECT_EQ(counter, 41);
}

// Larger than a socket's buffer, with every byte value, embedded zeros included, both ways.
TEST(ChildProcessPool, CarriesMessagesLargerThanTheSocketBufferIntact) {
  std::string big(1 << 20, '\0');
  for (std::size_t i = 0; i < big.size(); ++i) big[i] = static_cast<char>(i * 7 + i / 256);
  ChildProcessPool pool([](const std::string& request) { return request + request; });
  EXPECT_EQ(pool.Call(big), big + big);
  EXPECT_EQ(pool.Call(""), "");
}

TEST(ChildProcessPool, RethrowsTheServesExceptionMessageAndKeepsTheWorker) {
  ChildProcessPool pool([](const std::string& request) -> std::string {
    if (request == "bad") throw std::invalid_argument("bad leg 3");
    return "ok";
  });
  try {
    pool.Call("bad");
    FAIL() << "expected std::runtime_error";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "bad leg 3");
  }
  EXPECT_EQ(pool.Call("good"), "ok");
  EXPECT_EQ(pool.size(), 1);
}

TEST(ChildProcessPool, NamesTheSignalOfAWorkerThatDiedAndReplacesIt) {
  ChildProcessPool pool([](const std::string& request) -> std::string {
    if (request == "die") raise(SIGKILL);
    return std::to_string(getpid());
  });
  const std::string before = pool.Call("");
  try {
    pool.Call("die");
    FAIL() << "expected std::runtime_error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("killed by signal 9 (SIGKILL) before it answered"),
              std::string::npos)
        << e.what();
  }
  EXPECT_EQ(pool.size(), 0);
  EXPECT_NE(pool.Call(""), before);  // a new worker
}

// Two threads calling at once get two workers, each answering its own caller. (Both threads are
// started before either calls, so that no thread is allocating while a worker is forked: see
// ForkIsSafeBesideOtherThreads; while one thread forks, the other waits for the pool's mutex or
// talks to its worker.)
TEST(ChildProcessPool, ConcurrentCallsGetTheirOwnWorkersAndAnswers) {
  ChildProcessPool pool([](const std::string& request) {
    usleep(20000);  // both calls are in flight at once
    return request + "!";
  });
  std::string a, b;
  std::latch started(2);
  std::thread ta([&] {
    started.arrive_and_wait();
    a = pool.Call("a");
  });
  std::thread tb([&] {
    started.arrive_and_wait();
    b = pool.Call("b");
  });
  ta.join();
  tb.join();
  EXPECT_EQ(a, "a!");
  EXPECT_EQ(b, "b!");
  EXPECT_EQ(pool.size(), 2);
}

// Output buffered here but not yet written is not the worker's: a flush there would print it
// twice.
TEST(ChildProcessPool, LeavesThisProcessesBufferedOutputToThisProcess) {
  std::fputs("[buffered by the test, written once] ", stdout);  // no newline: stays buffered
  const std::size_t pending = __fpending(stdout);
  ChildProcessPool pool([](const std::string&) { return std::to_string(__fpending(stdout)); });
  EXPECT_EQ(pool.Call(""), "0");
  EXPECT_EQ(__fpending(stdout), pending);
  EXPECT_GT(pending, 0u);
  std::fflush(stdout);
}

TEST(ChildProcessPool, RunsTheForkHooksInThisProcessOnlyWhenItForks) {
  ChildProcessPool pool([](const std::string&) { return std::string("x"); });
  int before = 0, after = 0;
  const pid_t parent = getpid();
  pid_t seen = 0;
  for (int call = 0; call < 3; ++call) {
    pool.Call(
        "", [&] { ++before; },
        [&] {
          ++after;
          seen = getpid();
        });
  }
  EXPECT_EQ(before, 1);
  EXPECT_EQ(after, 1);
  EXPECT_EQ(seen, parent);
}

// Destroying the pool ends its workers: none is left as a child of this process.
TEST(ChildProcessPool, DestroyingThePoolEndsItsWorkers) {
  pid_t worker = 0;
  {
    ChildProcessPool pool(Pid);
    worker = std::stoi(pool.Call(""));
    EXPECT_EQ(kill(worker, 0), 0);  // alive
  }
  EXPECT_NE(kill(worker, 0), 0);  // reaped: no such process
}

}  // namespace
}  // namespace hpomdp
