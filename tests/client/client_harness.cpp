#include "client_harness.hpp"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <thread>

namespace scree::client::test {

namespace fs = std::filesystem;

namespace {

// One worker; --http-threads not passed: the client tests run the server with its default.
::scree::test::ServerConfig client_server_config(const fs::path& db_path, const std::vector<std::string>& extra_args) {
  ::scree::test::ServerConfig config(db_path, 1, extra_args);
  config.http_threads = 0;
  return config;
}

std::string shell_quote(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

// The client's environment: SCREE_SERVER, SCREE_API_KEY and SCREE_CA_FILE removed, then `env` applied.
void apply_env(const Env& env) {
  ::unsetenv("SCREE_SERVER");
  ::unsetenv("SCREE_API_KEY");
  ::unsetenv("SCREE_CA_FILE");
  for (const std::string& e : env) {
    const auto eq = e.find('=');
    if (eq == std::string::npos)
      ::unsetenv(e.c_str());
    else
      ::setenv(e.substr(0, eq).c_str(), e.substr(eq + 1).c_str(), 1);
  }
}

int exit_code_of(int status) { return WIFEXITED(status) ? WEXITSTATUS(status) : -1; }

}  // namespace

Server::Server(const fs::path& db_path, const std::vector<std::string>& extra_args)
    : process_(client_server_config(db_path, extra_args)) {}

ClientRun scree(const std::vector<std::string>& args, const Env& env) {
  TempDir dir;
  const fs::path err_path = dir.path() / "stderr";
  // Appended piece by piece: "literal" + std::string chains trip GCC 12's -Wrestrict.
  std::string command = "env -u SCREE_SERVER -u SCREE_API_KEY -u SCREE_CA_FILE";
  const auto word = [&command](const std::string& w) {
    command += ' ';
    command += shell_quote(w);
  };
  for (const auto& e : env) {
    if (e.find('=') == std::string::npos) command += " -u";
    word(e);
  }
  word(SCREE_CLIENT_PATH);
  for (const auto& a : args) word(a);
  command += " </dev/null 2>";
  command += shell_quote(err_path.string());
  ClientRun run;
  FILE* pipe = ::popen(command.c_str(), "r");
  if (!pipe) throw std::runtime_error("popen failed");
  char buf[4096];
  for (std::size_t n; (n = std::fread(buf, 1, sizeof buf, pipe)) > 0;) run.out.append(buf, n);
  run.exit_code = exit_code_of(::pclose(pipe));
  run.err = read_file(err_path);
  return run;
}

Background::Background(const std::vector<std::string>& args, bool stderr_on_tty) {
  std::string slave_name;
  if (stderr_on_tty) {
    tty_fd_ = ::posix_openpt(O_RDWR | O_NOCTTY);
    if (tty_fd_ < 0 || ::grantpt(tty_fd_) != 0 || ::unlockpt(tty_fd_) != 0)
      throw std::runtime_error("no pseudo-terminal available");
    slave_name = ::ptsname(tty_fd_);
  }
  std::vector<std::string> words = {SCREE_CLIENT_PATH};
  words.insert(words.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& w : words) argv.push_back(w.data());
  argv.push_back(nullptr);
  const std::string out_path = (dir_.path() / "stdout").string(), err_path = (dir_.path() / "stderr").string();
  pid_ = ::fork();
  if (pid_ < 0) throw std::runtime_error("fork failed");
  if (pid_ == 0) {
    apply_env({});
    const int in = ::open("/dev/null", O_RDONLY);
    const int out = ::open(out_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int err = stderr_on_tty ? ::open(slave_name.c_str(), O_WRONLY | O_NOCTTY)
                                  : ::open(err_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (in < 0 || out < 0 || err < 0) ::_exit(126);
    ::dup2(in, STDIN_FILENO);
    ::dup2(out, STDOUT_FILENO);
    ::dup2(err, STDERR_FILENO);
    ::execv(argv[0], argv.data());
    ::_exit(127);
  }
}

Background::~Background() {
  if (pid_ > 0) {
    ::kill(pid_, SIGKILL);
    ::waitpid(pid_, nullptr, 0);
  }
  if (tty_fd_ >= 0) ::close(tty_fd_);
}

void Background::interrupt() const {
  if (pid_ > 0) ::kill(pid_, SIGINT);
}

bool Background::wait_for_first_line(double timeout_s) const {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  while (read_file(dir_.path() / "stdout").find('\n') == std::string::npos) {
    if (std::chrono::steady_clock::now() > deadline) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return true;
}

ClientRun Background::finish(double timeout_s) {
  ClientRun run;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  int status = 0;
  for (;;) {
    if (tty_fd_ >= 0) {
      pollfd p{tty_fd_, POLLIN, 0};
      if (::poll(&p, 1, 20) > 0 && (p.revents & POLLIN)) {
        char buf[4096];
        const ssize_t n = ::read(tty_fd_, buf, sizeof buf);
        if (n > 0) run.err.append(buf, static_cast<std::size_t>(n));
      }
    } else {
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    if (::waitpid(pid_, &status, WNOHANG) == pid_) break;
    if (std::chrono::steady_clock::now() > deadline) {
      ::kill(pid_, SIGKILL);
      ::waitpid(pid_, &status, 0);
      status = -1;
      break;
    }
  }
  pid_ = -1;
  if (tty_fd_ >= 0) {  // what the client wrote last
    for (pollfd p{tty_fd_, POLLIN, 0}; ::poll(&p, 1, 0) > 0 && (p.revents & POLLIN);) {
      char buf[4096];
      const ssize_t n = ::read(tty_fd_, buf, sizeof buf);
      if (n <= 0) break;
      run.err.append(buf, static_cast<std::size_t>(n));
    }
  } else {
    run.err = read_file(dir_.path() / "stderr");
  }
  run.exit_code = status == -1 ? -1 : exit_code_of(status);
  run.out = read_file(dir_.path() / "stdout");
  return run;
}

nlohmann::json tiny_spec(const std::string& name, double end_time_s) {
  std::ifstream in(std::string(SCREE_EXAMPLES_DIR) + "/quick/phi_33.json");
  nlohmann::json spec = nlohmann::json::parse(in);
  spec["name"] = name;
  spec["tags"] = {"client-test"};
  spec["run"]["end_time_s"] = end_time_s;
  spec["run"]["settle_max_time_s"] = 0.2;
  return spec;
}

std::string write_json(const fs::path& dir, const std::string& name, const nlohmann::json& doc) {
  const fs::path path = dir / name;
  std::ofstream(path) << doc.dump(2);
  return path.string();
}

std::string read_file(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

bool xml_elements_balanced(const std::string& text) {
  std::vector<std::string> open;
  std::size_t i = 0;
  bool root_seen = false;
  while ((i = text.find('<', i)) != std::string::npos) {
    if (text.compare(i, 4, "<!--") == 0) {
      i = text.find("-->", i);
      if (i == std::string::npos) return false;
      continue;
    }
    if (text.compare(i, 9, "<![CDATA[") == 0) {
      i = text.find("]]>", i);
      if (i == std::string::npos) return false;
      continue;
    }
    const std::size_t end = text.find('>', i);
    if (end == std::string::npos) return false;
    const std::string tag = text.substr(i + 1, end - i - 1);
    i = end + 1;
    if (tag.empty() || tag[0] == '?' || tag[0] == '!') continue;
    if (tag[0] == '/') {
      const std::string name = tag.substr(1, tag.find_first_of(" \t\n") - 1);
      if (open.empty() || open.back() != name) return false;
      open.pop_back();
      continue;
    }
    if (open.empty() && root_seen) return false;  // a second root element
    root_seen = true;
    if (tag.back() == '/') continue;
    open.push_back(tag.substr(0, tag.find_first_of(" \t\n/")));
  }
  return root_seen && open.empty();
}

}  // namespace scree::client::test
