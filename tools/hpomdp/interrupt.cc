#include "tools/hpomdp/interrupt.h"

#include <unistd.h>

#include <csignal>
#include <cstring>
#include <stdexcept>

namespace hpomdp {

namespace {

// Process-wide, as the handlers are; lock-free atomics are safe to write from a handler.
std::atomic<bool> g_requested{false};
std::atomic<int> g_signal{0};
std::atomic<bool> g_installed{false};
bool g_terminal = false;  // stderr is a terminal; set before the handlers are installed
struct sigaction g_previous_int, g_previous_term, g_previous_hup;

// What the handler says, with write(2) (async-signal-safe): which signal stops the program, and
// that a later one does not end it sooner.
constexpr char kStopping[] =
    ": stopping (no new run starts, runs under way end at their next step); then the finished "
    "runs and summary.json are written\n";
constexpr char kAgain[] =
    "hpomdp: already stopping; writing the finished runs and summary.json, then exiting "
    "(SIGKILL ends it at once)\n";

void Say(const char* text, std::size_t size) {
  // What write returns cannot be acted on in a handler.
  [[maybe_unused]] const ssize_t written = write(STDERR_FILENO, text, size);
}

extern "C" void OnSignal(int signal) {
  int none = 0;
  if (g_signal.compare_exchange_strong(none, signal)) {
    // On a terminal the progress bar holds the line: the message starts a new one.
    if (g_terminal) Say("\n", 1);
    const char* name = signal == SIGINT    ? "hpomdp: SIGINT"
                       : signal == SIGTERM ? "hpomdp: SIGTERM"
                                           : "hpomdp: SIGHUP";
    Say(name, std::strlen(name));
    Say(kStopping, sizeof kStopping - 1);
  } else {
    Say(kAgain, sizeof kAgain - 1);
  }
  g_requested.store(true);
}

void Install(int signal, struct sigaction* previous) {
  struct sigaction action {};
  action.sa_handler = OnSignal;
  sigemptyset(&action.sa_mask);
  // SA_RESTART: system calls under way resume. The handler stays for later signals, which do
  // not end the process before the summary is written.
  action.sa_flags = SA_RESTART;
  sigaction(signal, &action, previous);
}

}  // namespace

InterruptCatcher::InterruptCatcher() {
  if (g_installed.exchange(true)) {
    throw std::logic_error("InterruptCatcher: one is already installed in this process");
  }
  g_requested = false;
  g_signal = 0;
  g_terminal = isatty(STDERR_FILENO) == 1;
  Install(SIGINT, &g_previous_int);
  Install(SIGTERM, &g_previous_term);
  Install(SIGHUP, &g_previous_hup);
}

InterruptCatcher::~InterruptCatcher() {
  sigaction(SIGINT, &g_previous_int, nullptr);
  sigaction(SIGTERM, &g_previous_term, nullptr);
  sigaction(SIGHUP, &g_previous_hup, nullptr);
  g_installed = false;
}

const std::atomic<bool>& InterruptCatcher::requested() const { return g_requested; }

int InterruptCatcher::signal() const { return g_signal.load(); }

const char* InterruptCatcher::signal_name() const {
  switch (signal()) {
    case SIGINT:
      return "SIGINT";
    case SIGTERM:
      return "SIGTERM";
    case SIGHUP:
      return "SIGHUP";
    default:
      return "";
  }
}

}  // namespace hpomdp
