// The HTTP front end's two lanes, with a handler whose writes are slow: reads are answered while
// writes wait, and writes beyond --max-pending-writes are refused at once (503, Retry-After).
#include <gtest/gtest.h>

#include <signal.h>

#include <atomic>
#include <chrono>
#include <thread>

#include "http/http_server.hpp"
#include "server_harness.hpp"

namespace scree::server::test {
namespace {

using Clock = std::chrono::steady_clock;

TEST(WriteLane, ReadsAreAnsweredWhileWritesWaitAndExtraWritesGet503) {
  ::signal(SIGPIPE, SIG_IGN);  // as scree-server's main does: a client that goes away is no signal
  boost::asio::io_context ioc;
  Log log;
  HttpLimits limits;
  limits.write_threads = 1;
  limits.max_pending_writes = 2;
  HttpServer server(
      ioc, {boost::asio::ip::make_address("127.0.0.1"), 0}, limits,
      [](Request& r) {
        if (r.method == "POST") std::this_thread::sleep_for(std::chrono::milliseconds(400));
        Response ok;
        ok.body = "{}";
        return ok;
      },
      log);
  server.start();
  std::vector<std::thread> io;
  for (int i = 0; i < 2; ++i) io.emplace_back([&] { ioc.run(); });
  const int port = server.local_endpoint().port();

  std::atomic<int> ok{0}, busy{0}, other{0};
  std::vector<std::thread> writers;
  for (int i = 0; i < 6; ++i)
    writers.emplace_back([&] {
      const HttpReply r = http(port, "POST", "/w", "{}", {{"Content-Type", "application/json"}});
      if (r.status == 200)
        ++ok;
      else if (r.status == 503 && !r.header("retry-after").empty())
        ++busy;
      else
        ++other;
    });
  std::this_thread::sleep_for(std::chrono::milliseconds(100));  // the writes are in
  const auto t = Clock::now();
  EXPECT_EQ(http(port, "GET", "/r").status, 200);
  EXPECT_LT(std::chrono::duration<double>(Clock::now() - t).count(), 0.1);
  for (auto& w : writers) w.join();
  EXPECT_EQ(ok.load(), 2);
  EXPECT_EQ(busy.load(), 4);
  EXPECT_EQ(other.load(), 0);

  server.stop();
  ioc.stop();
  for (auto& t : io) t.join();
}

}  // namespace
}  // namespace scree::server::test
