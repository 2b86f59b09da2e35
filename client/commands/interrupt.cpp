#include "commands/interrupt.hpp"

#include <atomic>

namespace scree::client {

namespace {

// A signal handler can reach only static storage: this flag is the one piece of it, set by
// SIGINT while a wait is in progress and read by the polling loop.
std::atomic<bool>& flag() {
  static std::atomic<bool> f{false};
  return f;
}

extern "C" void on_sigint(int) { flag().store(true); }

}  // namespace

InterruptGuard::InterruptGuard() {
  flag().store(false);
  struct sigaction sa {};
  sa.sa_handler = on_sigint;
  sa.sa_flags = SA_RESETHAND;  // a second Ctrl-C ends the client at once
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, &previous_);
}

InterruptGuard::~InterruptGuard() { sigaction(SIGINT, &previous_, nullptr); }

bool interrupted() { return flag().load(); }

}  // namespace scree::client
