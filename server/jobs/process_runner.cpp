#include "jobs/process_runner.hpp"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <sstream>

#include "jobs/spawn_child.hpp"
#include "jobs/unique_fd.hpp"

namespace scree::server {

namespace {

std::string first_line(const std::string& s) {
  std::string line = s.substr(0, s.find('\n'));
  while (!line.empty() && (line.back() == '\r' || line.back() == ' ')) line.pop_back();
  return line;
}

// PATH lookup before fork: after fork only async-signal-safe calls are allowed.
std::string resolve(const std::string& program) {
  if (program.find('/') != std::string::npos) return program;
  const char* path = std::getenv("PATH");
  std::istringstream dirs(path ? path : "/usr/local/bin:/usr/bin:/bin");
  for (std::string dir; std::getline(dirs, dir, ':');) {
    const std::string candidate = (dir.empty() ? "." : dir) + "/" + program;
    if (::access(candidate.c_str(), X_OK) == 0) return candidate;
  }
  return "";
}

bool make_pipe(UniqueFd& read_end, UniqueFd& write_end) {
  int fds[2];
  if (::pipe2(fds, O_CLOEXEC) != 0) return false;
  read_end = UniqueFd(fds[0]);
  write_end = UniqueFd(fds[1]);
  return true;
}

}  // namespace

std::string CommandResult::describe(const std::string& program) const {
  if (!started) return program + ": " + error;
  if (timed_out) return program + ": " + error;
  std::string text = program + ": exit code " + std::to_string(exit_code);
  const std::string detail = first_line(err.empty() ? out : err);
  if (!detail.empty()) text += ": " + detail;
  return text;
}

CommandResult run_command(const std::vector<std::string>& argv, double timeout_s, std::size_t max_output_bytes) {
  CommandResult r;
  if (argv.empty()) {
    r.error = "empty command";
    return r;
  }
  const std::string exe = resolve(argv[0]);
  if (exe.empty()) {
    r.error = "not found on PATH";
    return r;
  }
  std::vector<std::string> args = argv;
  std::vector<char*> cargv;
  for (std::string& a : args) cargv.push_back(a.data());
  cargv.push_back(nullptr);

  UniqueFd out_r, out_w, err_r, err_w;
  if (!make_pipe(out_r, out_w) || !make_pipe(err_r, err_w)) {
    r.error = std::string("pipe: ") + std::strerror(errno);
    return r;
  }
  SpawnRequest spawn;
  spawn.path = exe.c_str();
  spawn.argv = cargv.data();
  spawn.stdout_fd = out_w.get();
  spawn.stderr_fd = err_w.get();
  spawn.new_process_group = true;
  const pid_t pid = spawn_child(spawn);
  if (pid < 0) {
    r.error = std::string("fork: ") + std::strerror(errno);
    return r;
  }
  r.started = true;
  out_w.reset();
  err_w.reset();

  using Clock = std::chrono::steady_clock;
  const auto deadline =
      Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(timeout_s));
  UniqueFd* fds[2] = {&out_r, &err_r};
  std::string* sinks[2] = {&r.out, &r.err};
  char buf[4096];
  while (out_r.valid() || err_r.valid()) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now()).count();
    if (left <= 0) {
      ::kill(-pid, SIGKILL);
      ::kill(pid, SIGKILL);
      r.timed_out = true;
      r.error = "no answer within " + std::to_string(timeout_s) + " s (killed)";
      break;
    }
    pollfd p[2] = {{out_r.get(), POLLIN, 0}, {err_r.get(), POLLIN, 0}};
    const int n = ::poll(p, 2, static_cast<int>(std::min<long long>(left, 1000)));
    if (n < 0 && errno != EINTR) break;
    if (n <= 0) continue;
    for (int i = 0; i < 2; ++i) {
      if (!(p[i].revents & (POLLIN | POLLHUP | POLLERR))) continue;
      const ssize_t got = ::read(fds[i]->get(), buf, sizeof buf);
      if (got <= 0) {
        fds[i]->reset();
        continue;
      }
      if (sinks[i]->size() < max_output_bytes)
        sinks[i]->append(buf, std::min(static_cast<std::size_t>(got), max_output_bytes - sinks[i]->size()));
    }
  }
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (WIFEXITED(status))
    r.exit_code = WEXITSTATUS(status);
  else if (WIFSIGNALED(status))
    r.exit_code = 128 + WTERMSIG(status);
  if (!r.timed_out && r.exit_code == 127 && r.out.empty() && r.err.empty()) r.error = "cannot execute " + exe;
  return r;
}

}  // namespace scree::server
