#include "tools/hpomdp/interrupt.h"

#include <csignal>
#include <stdexcept>

namespace hpomdp {

namespace {

// Process-wide, as the handlers are; lock-free atomics are safe to write from a handler.
std::atomic<bool> g_requested{false};
std::atomic<int> g_signal{0};
std::atomic<bool> g_installed{false};
struct sigaction g_previous_int, g_previous_term;

extern "C" void OnSignal(int signal) {
  int none = 0;
  g_signal.compare_exchange_strong(none, signal);
  g_requested.store(true);
}

void Install(int signal, struct sigaction* previous) {
  struct sigaction action {};
  action.sa_handler = OnSignal;
  sigemptyset(&action.sa_mask);
  // SA_RESETHAND: the default action again after the first signal (a second Ctrl-C ends the
  // process); SA_RESTART: system calls under way resume.
  action.sa_flags = SA_RESETHAND | SA_RESTART;
  sigaction(signal, &action, previous);
}

}  // namespace

InterruptCatcher::InterruptCatcher() {
  if (g_installed.exchange(true)) {
    throw std::logic_error("InterruptCatcher: one is already installed in this process");
  }
  g_requested = false;
  g_signal = 0;
  Install(SIGINT, &g_previous_int);
  Install(SIGTERM, &g_previous_term);
}

InterruptCatcher::~InterruptCatcher() {
  sigaction(SIGINT, &g_previous_int, nullptr);
  sigaction(SIGTERM, &g_previous_term, nullptr);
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
    default:
      return "";
  }
}

}  // namespace hpomdp
