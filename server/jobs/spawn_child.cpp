#include "jobs/spawn_child.hpp"

#include <fcntl.h>
#include <pthread.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <unistd.h>

#include <initializer_list>

extern char** environ;

namespace scree::server {

pid_t spawn_child(const SpawnRequest& request) {
  const pid_t parent = ::getpid();
  sigset_t all_signals, previous_mask;
  ::sigfillset(&all_signals);
  ::pthread_sigmask(SIG_SETMASK, &all_signals, &previous_mask);
  const pid_t pid = ::fork();
  if (pid != 0) {
    ::pthread_sigmask(SIG_SETMASK, &previous_mask, nullptr);
    return pid;  // the child's pid, or -1 (errno from fork is kept: pthread_sigmask does not set it)
  }
  for (int sig : {SIGINT, SIGTERM, SIGHUP, SIGPIPE, SIGCHLD}) ::signal(sig, SIG_DFL);
  ::pthread_sigmask(SIG_SETMASK, &previous_mask, nullptr);
  if (request.new_process_group) ::setpgid(0, 0);
  // Only the child's own limits change: the server and the rest of the machine are untouched.
  if (request.address_space_bytes > 0) {
    const rlimit limit{request.address_space_bytes, request.address_space_bytes};
    ::setrlimit(RLIMIT_AS, &limit);
  }
  // A failed nice leaves the run at the server's priority: still a run.
  if (request.nice_increment > 0) [[maybe_unused]]
    const int niceness = ::nice(request.nice_increment);
  ::prctl(PR_SET_PDEATHSIG, SIGKILL);
  if (::getppid() != parent) ::_exit(127);  // the server died before prctl took effect
  const int devnull = ::open("/dev/null", O_RDONLY);
  if (devnull >= 0) ::dup2(devnull, STDIN_FILENO);
  ::dup2(request.stdout_fd, STDOUT_FILENO);
  ::dup2(request.stderr_fd, STDERR_FILENO);
  ::close_range(3, ~0U, 0);
  ::execve(request.path, request.argv, request.envp ? request.envp : environ);
  ::_exit(127);
}

}  // namespace scree::server
