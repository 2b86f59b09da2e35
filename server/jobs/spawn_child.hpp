#pragma once
// Starts a child process the one safe way for this server: signals blocked across fork (the
// child inherits Asio's SIGINT/SIGTERM handlers, and a SIGTERM sent to cancel the run before
// execve would run them in the child, which writes to Asio's inherited self-pipe and stops the
// server), default dispositions restored in the child before it unblocks them, killed if the
// server dies (PR_SET_PDEATHSIG), stdin from /dev/null, stdout/stderr to the given pipes, every
// other descriptor closed. Everything passed in must be prepared before the call: the child
// makes only async-signal-safe calls.
#include <sys/types.h>

namespace scree::server {

struct SpawnRequest {
  const char* path = nullptr;   // executable (already resolved; no PATH lookup)
  char* const* argv = nullptr;  // null-terminated
  char* const* envp = nullptr;  // null-terminated; nullptr: the server's environment
  int stdout_fd = -1, stderr_fd = -1;
  bool new_process_group = false;              // setpgid(0, 0), so kill(-pid) reaches its children too
  unsigned long long address_space_bytes = 0;  // RLIMIT_AS of the child; 0: the server's
  int nice_increment = 0;                      // added to the child's nice value
};

// The child's pid, or -1 with errno set when fork failed. A child that cannot exec exits 127.
pid_t spawn_child(const SpawnRequest& request);

}  // namespace scree::server
