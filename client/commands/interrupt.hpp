#pragma once
// Ctrl-C while following a job or a calibration: InterruptGuard installs a SIGINT handler for its
// lifetime (RAII; a second Ctrl-C ends the client at once) and interrupted() tells whether it came.
#include <signal.h>

namespace scree::client {

class InterruptGuard {
 public:
  InterruptGuard();
  ~InterruptGuard();
  InterruptGuard(const InterruptGuard&) = delete;
  InterruptGuard& operator=(const InterruptGuard&) = delete;

 private:
  struct sigaction previous_ {};
};

// True once SIGINT arrived while an InterruptGuard was alive (reset when one is created).
bool interrupted();

}  // namespace scree::client
