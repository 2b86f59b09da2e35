#include "http/http_server.hpp"

#include <algorithm>
#include <atomic>
#include <boost/asio/post.hpp>
#include <boost/asio/strand.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <chrono>
#include <optional>
#include <vector>

#include "http/beast_message.hpp"
#include "http/problem.hpp"

namespace scree::server {

namespace beast = boost::beast;
namespace http = beast::http;
namespace net = boost::asio;
using tcp = net::ip::tcp;

struct HttpServer::State {
  State(net::io_context& i, HttpLimits l, RequestHandler h, Log& lg, net::thread_pool& w)
      : ioc(i), acceptor(net::make_strand(i)), limits(l), handler(std::move(h)), log(lg), write_pool(w) {}
  net::io_context& ioc;
  tcp::acceptor acceptor;
  HttpLimits limits;
  RequestHandler handler;
  Log& log;
  net::thread_pool& write_pool;
  std::atomic<std::size_t> pending_writes{0};
};

namespace {

class Session : public std::enable_shared_from_this<Session> {
 public:
  Session(tcp::socket socket, std::shared_ptr<HttpServer::State> state)
      : stream_(std::move(socket)), state_(std::move(state)) {}

  void start() {
    net::dispatch(stream_.get_executor(), [self = shared_from_this()] { self->read(); });
  }

 private:
  void read() {
    parser_.emplace();
    parser_->body_limit(state_->limits.max_body_bytes);
    parser_->header_limit(static_cast<std::uint32_t>(state_->limits.max_header_bytes));
    stream_.expires_after(std::chrono::milliseconds(static_cast<long>(state_->limits.idle_timeout_s * 1000)));
    http::async_read(stream_, buffer_, *parser_,
                     [self = shared_from_this()](beast::error_code ec, std::size_t) { self->on_read(ec); });
  }

  void on_read(beast::error_code ec) {
    if (ec == http::error::end_of_stream || ec == beast::error::timeout || ec == net::error::operation_aborted ||
        ec == net::error::connection_reset || ec == net::error::eof) {
      close();
      return;
    }
    if (ec == http::error::body_limit) {
      send(problem(413, "Content Too Large",
                   "the body is over the limit of " + std::to_string(state_->limits.max_body_bytes) + " bytes"),
           11, false, false);
      return;
    }
    if (ec == http::error::header_limit) {
      send(problem(431, "Request Header Fields Too Large", "the request headers are too large"), 11, false, false);
      return;
    }
    if (ec) {
      send(problem(400, "Bad Request", "malformed HTTP request: " + ec.message()), 11, false, false);
      return;
    }
    auto& req = parser_->get();
    const bool keep_alive = req.keep_alive();
    const unsigned version = req.version();
    const bool head = req.method() == http::verb::head;
    auto parsed = from_beast(req);
    if (!parsed) {
      send(problem(400, "Bad Request", "malformed request target"), version, false, head);
      return;
    }
    Request r = std::move(*parsed);
    if (req.method() == http::verb::get || head) {
      send(handle(r), version, keep_alive, head);
      return;
    }
    if (state_->pending_writes.fetch_add(1) >= state_->limits.max_pending_writes) {
      --state_->pending_writes;
      Response busy = problem(503, "Service Unavailable",
                              "too many write requests are waiting (" +
                                  std::to_string(state_->limits.max_pending_writes) + "); retry later");
      busy.with_header("Retry-After", "1");
      send(busy, version, keep_alive, head);
      return;
    }
    net::post(state_->write_pool, [self = shared_from_this(), r = std::move(r), version, keep_alive]() mutable {
      Response response = self->handle(r);
      --self->state_->pending_writes;
      net::post(self->stream_.get_executor(), [self, response = std::move(response), version, keep_alive] {
        self->send(response, version, keep_alive, false);
      });
    });
  }

  Response handle(Request& r) {
    try {
      return state_->handler(r);
    } catch (const std::exception& e) {
      state_->log.info(std::string("unhandled error: ") + e.what());
      return problem(500, "Internal Server Error", "unexpected error");
    }
  }

  void send(const Response& r, unsigned version, bool keep_alive, bool head) {
    auto res = std::make_shared<BeastResponse>(to_beast(r, version, keep_alive, head));
    stream_.expires_after(std::chrono::seconds(30));
    http::async_write(stream_, *res, [self = shared_from_this(), res](beast::error_code ec, std::size_t) {
      if (ec) {
        self->close();
        return;
      }
      if (!res->keep_alive()) {
        self->drain_then_close();
        return;
      }
      self->read();
    });
  }

  // After an early answer (413, 400) the client may still be sending: stop writing, read and
  // discard for a moment, so that closing does not reset the connection before it reads the answer.
  void drain_then_close() {
    beast::error_code ec;
    stream_.socket().shutdown(tcp::socket::shutdown_send, ec);
    stream_.expires_after(std::chrono::seconds(2));
    drain_buffer_.resize(16384);
    drain();
  }

  void drain() {
    stream_.async_read_some(net::buffer(drain_buffer_), [self = shared_from_this()](beast::error_code ec, std::size_t) {
      if (ec) {
        self->close();
        return;
      }
      self->drain();
    });
  }

  void close() {
    beast::error_code ec;
    stream_.socket().shutdown(tcp::socket::shutdown_send, ec);
    stream_.socket().close(ec);
  }

  beast::tcp_stream stream_;
  beast::flat_buffer buffer_;
  std::vector<char> drain_buffer_;
  std::optional<http::request_parser<http::string_body>> parser_;
  std::shared_ptr<HttpServer::State> state_;
};

void accept_next(const std::shared_ptr<HttpServer::State>& state) {
  state->acceptor.async_accept(net::make_strand(state->ioc), [state](beast::error_code ec, tcp::socket socket) {
    if (ec == net::error::operation_aborted || !state->acceptor.is_open()) return;
    if (!ec) std::make_shared<Session>(std::move(socket), state)->start();
    accept_next(state);
  });
}

}  // namespace

HttpServer::HttpServer(net::io_context& ioc, const tcp::endpoint& endpoint, HttpLimits limits, RequestHandler handler,
                       Log& log)
    : write_pool_(std::make_unique<net::thread_pool>(static_cast<std::size_t>(std::max(limits.write_threads, 1)))),
      state_(std::make_shared<State>(ioc, limits, std::move(handler), log, *write_pool_)) {
  auto& a = state_->acceptor;
  a.open(endpoint.protocol());
  a.set_option(net::socket_base::reuse_address(true));
  a.bind(endpoint);
  a.listen(net::socket_base::max_listen_connections);
}

HttpServer::~HttpServer() { write_pool_->join(); }

tcp::endpoint HttpServer::local_endpoint() const { return state_->acceptor.local_endpoint(); }

void HttpServer::start() { accept_next(state_); }

void HttpServer::stop() {
  net::post(state_->acceptor.get_executor(), [state = state_] {
    beast::error_code ec;
    state->acceptor.close(ec);
  });
}

}  // namespace scree::server
