#include "support/server_process.hpp"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <iostream>
#include <iterator>
#include <stdexcept>

#include <gtest/gtest.h>

// Set by tests/support/CMakeLists.txt where the targets exist.
#ifndef SCREE_SERVER_PATH
#define SCREE_SERVER_PATH ""
#endif
#ifndef SCREE_SIM_PATH
#define SCREE_SIM_PATH ""
#endif

namespace scree::test {

namespace {

std::vector<char*> argv_of(std::vector<std::string>& args) {
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  return argv;
}

void require_server_binary() {
  if (std::string(SCREE_SERVER_PATH).empty())
    throw std::runtime_error("this build has no scree-server target (SCREE_SERVER_PATH unset)");
}

}  // namespace

ServerProcess::ServerProcess(ServerConfig c) {
  require_server_binary();
  std::vector<std::string> args = {SCREE_SERVER_PATH,
                                   "--db",
                                   c.db_path.string(),
                                   "--listen",
                                   c.listen,
                                   "--workers",
                                   std::to_string(c.workers),
                                   "--threads-per-job",
                                   "1",
                                   "--sim",
                                   SCREE_SIM_PATH};
  if (c.http_threads > 0) args.insert(args.end(), {"--http-threads", std::to_string(c.http_threads)});
  // Runs at the tests' own priority: a shared test machine's load must not starve them.
  args.insert(args.end(), {"--progress-interval-s", "0.2", "--job-nice", "0"});
  args.insert(args.end(), c.extra_args.begin(), c.extra_args.end());
  auto argv = argv_of(args);
  int out[2];
  if (::pipe2(out, O_CLOEXEC) != 0) throw std::runtime_error("pipe failed");
  const std::string log_path = c.db_path.string() + ".log";
  log_path_ = log_path;
  pid_ = ::fork();
  if (pid_ == 0) {
    ::dup2(out[1], STDOUT_FILENO);
    const int log = ::open(log_path.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
    if (log >= 0) ::dup2(log, STDERR_FILENO);
    ::execv(argv[0], argv.data());
    ::_exit(127);
  }
  ::close(out[1]);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(15);
  std::string text;
  while (text.find('\n') == std::string::npos && std::chrono::steady_clock::now() < deadline) {
    pollfd p{out[0], POLLIN, 0};
    if (::poll(&p, 1, 200) <= 0) continue;
    char buf[256];
    const ssize_t n = ::read(out[0], buf, sizeof buf);
    if (n <= 0) break;
    text.append(buf, static_cast<std::size_t>(n));
  }
  ::close(out[0]);
  const auto nl = text.find('\n');
  if (nl == std::string::npos) {
    terminate();
    throw std::runtime_error("scree-server did not print its listening line; stdout: '" + text + "'");
  }
  line_ = text.substr(0, nl);
  port_ = std::stoi(line_.substr(line_.rfind(':') + 1));
}

ServerProcess::~ServerProcess() {
  if (pid_ > 0 && ::testing::Test::HasFailure()) {
    int status = 0;
    const bool exited = ::waitpid(pid_, &status, WNOHANG) == pid_;
    std::ifstream in(log_path_);
    std::string log((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (log.size() > 6000) log = "..." + log.substr(log.size() - 6000);
    std::cerr << "scree-server " << (exited ? "had exited (status " + std::to_string(status) + ")" : "still running")
              << "; its log:\n"
              << log << "\n";
    if (exited) pid_ = -1;
  }
  if (pid_ > 0) terminate();
}

void ServerProcess::kill9() {
  if (pid_ <= 0) return;
  ::kill(pid_, SIGKILL);
  int status = 0;
  ::waitpid(pid_, &status, 0);
  pid_ = -1;
}

int ServerProcess::terminate() {
  if (pid_ <= 0) return -1;
  ::kill(pid_, SIGTERM);
  int status = 0;
  ::waitpid(pid_, &status, 0);
  pid_ = -1;
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

int run_server_to_exit(const std::vector<std::string>& extra, std::string* stderr_text) {
  require_server_binary();
  std::vector<std::string> args = {SCREE_SERVER_PATH};
  args.insert(args.end(), extra.begin(), extra.end());
  auto argv = argv_of(args);
  int err[2];
  if (::pipe2(err, O_CLOEXEC) != 0) return -1;
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::dup2(err[1], STDERR_FILENO);
    const int devnull = ::open("/dev/null", O_WRONLY);
    ::dup2(devnull, STDOUT_FILENO);
    ::execv(argv[0], argv.data());
    ::_exit(127);
  }
  ::close(err[1]);
  std::string text;
  char buf[512];
  for (ssize_t n; (n = ::read(err[0], buf, sizeof buf)) > 0;) text.append(buf, static_cast<std::size_t>(n));
  ::close(err[0]);
  int status = 0;
  ::waitpid(pid, &status, 0);
  if (stderr_text) *stderr_text = text;
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

}  // namespace scree::test
