#pragma once
// The HTTP/1.1 front end on Boost.Beast: an acceptor and one session per connection (keep-alive,
// a read timeout, header and body limits). Each request becomes a scree::server::Request and
// goes to the handler; the handler's Response is written back. A body over the limit is answered
// 413 as soon as its Content-Length is read, before the body is.
//
// Two lanes: reads (GET, HEAD) are handled on the I/O threads, writes (every other method) on a
// pool of write threads. Writes wait for the database's one writer; on the I/O threads they
// would hold the threads that answer reads and /healthz. A write that finds max_pending_writes
// already waiting is answered 503 with Retry-After at once.
#include <cstddef>
#include <functional>
#include <memory>

#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <boost/asio/thread_pool.hpp>

#include "http/message.hpp"
#include "util/log.hpp"

namespace scree::server {

struct HttpLimits {
  std::size_t max_body_bytes = 1 << 20;
  std::size_t max_header_bytes = 16 << 10;
  double idle_timeout_s = 30.0;          // s a connection may take to send a request
  int write_threads = 2;                 // threads that run write requests
  std::size_t max_pending_writes = 256;  // write requests queued or running; more get 503
};

using RequestHandler = std::function<Response(Request&)>;

class HttpServer {
 public:
  // Binds and listens; throws boost::system::system_error when it cannot.
  HttpServer(boost::asio::io_context& ioc, const boost::asio::ip::tcp::endpoint& endpoint, HttpLimits limits,
             RequestHandler handler, Log& log);
  // Waits for the write requests already taken to finish.
  ~HttpServer();
  boost::asio::ip::tcp::endpoint local_endpoint() const;
  void start();
  void stop();  // stops accepting; open sessions end with the io_context

  struct State;  // acceptor and settings, shared with the sessions

 private:
  // Owned here, not by State: queued write tasks hold sessions, which hold State.
  std::unique_ptr<boost::asio::thread_pool> write_pool_;
  std::shared_ptr<State> state_;
};

}  // namespace scree::server
