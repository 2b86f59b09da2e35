#include "fake_server.hpp"

#include <netinet/in.h>
#include <openssl/err.h>
#include <openssl/ssl.h>
#include <poll.h>
#include <pthread.h>
#include <signal.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cstdlib>
#include <stdexcept>

namespace scree::client::test {

void FakeServer::TlsContextFree::operator()(ssl_ctx_st* context) const { SSL_CTX_free(context); }

// One accepted connection, plain or TLS, closed on destruction.
class FakeServer::Connection {
 public:
  Connection(int fd, SSL_CTX* tls) : fd_(fd) {
    if (tls == nullptr) return;
    ssl_ = SSL_new(tls);
    SSL_set_fd(ssl_, fd_);
    handshake_ok_ = SSL_accept(ssl_) == 1;  // fails when the client rejects the certificate
  }
  ~Connection() {
    if (ssl_ != nullptr) {
      if (handshake_ok_) SSL_shutdown(ssl_);
      SSL_free(ssl_);
    }
    if (fd_ >= 0) ::close(fd_);
  }
  Connection(const Connection&) = delete;
  Connection& operator=(const Connection&) = delete;

  bool usable() const { return ssl_ == nullptr || handshake_ok_; }
  long read(char* buffer, int size) {
    return ssl_ != nullptr ? SSL_read(ssl_, buffer, size) : ::recv(fd_, buffer, static_cast<std::size_t>(size), 0);
  }
  bool write(const std::string& bytes) {
    if (ssl_ != nullptr)
      return SSL_write(ssl_, bytes.data(), static_cast<int>(bytes.size())) == static_cast<int>(bytes.size());
    return ::send(fd_, bytes.data(), bytes.size(), MSG_NOSIGNAL) == static_cast<long>(bytes.size());
  }

 private:
  int fd_;
  SSL* ssl_ = nullptr;
  bool handshake_ok_ = false;
};

FakeServer::FakeServer(Behaviour behaviour, std::string answer, std::optional<TlsFiles> tls)
    : behaviour_(behaviour), answer_(std::move(answer)) {
  if (tls) {
    tls_.reset(SSL_CTX_new(TLS_server_method()));
    if (!tls_ || SSL_CTX_use_certificate_chain_file(tls_.get(), tls->certificate_pem.c_str()) != 1 ||
        SSL_CTX_use_PrivateKey_file(tls_.get(), tls->private_key_pem.c_str(), SSL_FILETYPE_PEM) != 1)
      throw std::runtime_error("fake server: cannot load the certificate and key");
  }
  listen_fd_ = ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  socklen_t length = sizeof address;
  if (listen_fd_ < 0 || ::bind(listen_fd_, reinterpret_cast<sockaddr*>(&address), sizeof address) != 0 ||
      ::listen(listen_fd_, 16) != 0 || ::getsockname(listen_fd_, reinterpret_cast<sockaddr*>(&address), &length) != 0)
    throw std::runtime_error("fake server: cannot listen on 127.0.0.1");
  port_ = ntohs(address.sin_port);
  thread_ = std::thread([this] { run(); });
}

FakeServer::~FakeServer() {
  stop_ = true;
  thread_.join();
  for (const int fd : held_fds_) ::close(fd);
  ::close(listen_fd_);
}

std::vector<std::string> FakeServer::requests() const {
  const std::lock_guard lock(mutex_);
  return requests_;
}

void FakeServer::run() {
  // A client that hangs up makes a write fail with EPIPE here instead of killing the test.
  sigset_t pipe_signal;
  sigemptyset(&pipe_signal);
  sigaddset(&pipe_signal, SIGPIPE);
  pthread_sigmask(SIG_BLOCK, &pipe_signal, nullptr);
  while (!stop_) {
    pollfd waiting{listen_fd_, POLLIN, 0};
    if (::poll(&waiting, 1, 50) <= 0) continue;
    const int fd = ::accept4(listen_fd_, nullptr, nullptr, SOCK_CLOEXEC);
    if (fd < 0) continue;
    if (behaviour_ == Behaviour::silent) {
      held_fds_.push_back(fd);
      continue;
    }
    const timeval read_limit{5, 0};  // a client that sends nothing must not hold the thread
    ::setsockopt(fd, SOL_SOCKET, SO_RCVTIMEO, &read_limit, sizeof read_limit);
    Connection connection(fd, tls_.get());
    if (connection.usable()) serve(connection);
  }
}

void FakeServer::serve(Connection& connection) {
  if (!read_request(connection)) return;
  if (behaviour_ == Behaviour::answer) {
    connection.write(answer_);
    return;
  }
  for (const char c : answer_)
    if (!connection.write(std::string(1, c)) || !sleep_unless_stopped(1000)) return;
}

// Reads the head and the body its Content-Length announces; false when the client sent none.
bool FakeServer::read_request(Connection& connection) {
  std::string request;
  char buffer[4096];
  std::size_t head_end = std::string::npos, body_bytes = 0;
  while (head_end == std::string::npos || request.size() < head_end + 4 + body_bytes) {
    const long n = connection.read(buffer, sizeof buffer);
    if (n <= 0) return false;
    request.append(buffer, static_cast<std::size_t>(n));
    if (head_end == std::string::npos && (head_end = request.find("\r\n\r\n")) != std::string::npos) {
      const auto at = request.find("Content-Length: ");
      if (at != std::string::npos && at < head_end) body_bytes = std::strtoul(request.c_str() + at + 16, nullptr, 10);
    }
  }
  const std::lock_guard lock(mutex_);
  requests_.push_back(std::move(request));
  return true;
}

bool FakeServer::sleep_unless_stopped(int milliseconds) const {
  for (int waited = 0; waited < milliseconds; waited += 50) {
    if (stop_) return false;
    ::usleep(50 * 1000);
  }
  return !stop_;
}

TlsFiles make_self_signed_certificate(const std::string& dir) {
  TlsFiles files{dir + "/cert.pem", dir + "/key.pem"};
  const std::string command =
      "openssl req -x509 -newkey ec -pkeyopt ec_paramgen_curve:prime256v1 -nodes -days 1 -subj /CN=127.0.0.1"
      " -addext subjectAltName=IP:127.0.0.1,DNS:localhost -keyout '" +
      files.private_key_pem + "' -out '" + files.certificate_pem + "' >/dev/null 2>&1";
  if (std::system(command.c_str()) != 0) throw std::runtime_error("openssl could not make a test certificate");
  return files;
}

std::string json_answer(const std::string& body) {
  return "HTTP/1.1 200 OK\r\nContent-Type: application/json\r\nContent-Length: " + std::to_string(body.size()) +
         "\r\nConnection: close\r\n\r\n" + body;
}

}  // namespace scree::client::test
