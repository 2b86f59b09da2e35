// The HTTP layer without sockets: raw bytes through Beast's request parser (the server's header
// and body limits), the conversion to the server's Request (from_beast), the router and every
// handler (dispatch, on a store in a temporary directory, a worker pool that runs nothing), and
// the answer back through Beast (to_beast) and its serializer. Up to 4 pipelined requests per
// input. Invariants: no exception escapes dispatch; no answer is a 500; the serialized answer
// parses as one HTTP response with the same status and body (a header value that broke the
// framing would not).
#include <stdlib.h>
#include <unistd.h>

#include <boost/beast/core/flat_buffer.hpp>
#include <boost/beast/http/parser.hpp>
#include <boost/beast/http/read.hpp>
#include <boost/beast/http/write.hpp>
#include <filesystem>
#include <memory>
#include <sstream>

#include "api/routes.hpp"
#include "fuzz_check.hpp"
#include "http/beast_message.hpp"
#include "jobs/executor.hpp"
#include "targets.hpp"

namespace scree::fuzz {

namespace {

namespace http = boost::beast::http;
using namespace scree::server;

class NoRunExecutor final : public Executor {
 public:
  ExecutionOutcome run(const ExecutionRequest&, const ProgressCallback&, const StopSignal&) override {
    return {ExecutionStatus::failed, "", "not run by the fuzz harness"};
  }
};

// The API in-process, as tests/server/api_fixture.hpp has it, on a database in a temporary
// directory (in /dev/shm where there is one: the writes' fsyncs are what costs).
class Api {
 public:
  Api() {
    const std::filesystem::path base =
        std::filesystem::exists("/dev/shm") ? "/dev/shm" : std::filesystem::temp_directory_path();
    std::string templ = (base / "scree-fuzz-http-XXXXXX").string();
    check(::mkdtemp(templ.data()) != nullptr, "mkdtemp failed");
    dir_ = templ;
    store_ = std::make_unique<Store>((dir_ / "api.db").string());
    WorkerPoolOptions no_workers;
    no_workers.workers = 0;
    pool_ = std::make_unique<WorkerPool>(*store_, executor_, metrics_, log_, no_workers);
    ctx_ = std::make_unique<ApiContext>(ApiContext{*store_, *pool_, metrics_, log_, keys_, false, "{}", "{}", "fuzz",
                                                   nullptr, AdmissionLimits{}, nullptr});
    router_ = std::make_unique<Router>(make_router(*ctx_));
  }
  ~Api() {
    router_.reset();
    ctx_.reset();
    pool_.reset();
    store_.reset();
    std::error_code ec;
    std::filesystem::remove_all(dir_, ec);
  }
  Api(const Api&) = delete;
  Api& operator=(const Api&) = delete;
  Response answer(Request& r) { return dispatch(*router_, *ctx_, r); }

 private:
  std::filesystem::path dir_;
  ApiKeys keys_;
  Log log_;
  Metrics metrics_;
  NoRunExecutor executor_;
  std::unique_ptr<Store> store_;
  std::unique_ptr<WorkerPool> pool_;
  std::unique_ptr<ApiContext> ctx_;
  std::unique_ptr<Router> router_;
};

// The answer as sent, parsed back as a client would.
void check_wire(const BeastResponse& res, bool head) {
  std::ostringstream wire;
  wire << res;
  const std::string bytes = wire.str();
  http::response_parser<http::string_body> parser;
  parser.skip(head);
  parser.body_limit(std::uint64_t{1} << 32);
  boost::beast::error_code ec;
  // put() stops after the header (and after each body piece): feed it until it is done.
  std::size_t used = 0;
  while (!ec && !parser.is_done() && used < bytes.size()) {
    const std::size_t n = parser.put(boost::asio::buffer(bytes.data() + used, bytes.size() - used), ec);
    if (n == 0) break;
    used += n;
  }
  if (!ec && !parser.is_done()) parser.put_eof(ec);
  check(!ec && parser.is_done(), "the serialized answer does not parse as an HTTP response: " + ec.message());
  check(used == bytes.size(), "the serialized answer has bytes after the response");
  check(parser.get().result_int() == res.result_int(), "the serialized answer has another status");
  if (!head) check(parser.get().body() == res.body(), "the serialized answer has another body");
}

}  // namespace

int http(const std::uint8_t* data, std::size_t size) {
  // One API for the whole run (a store per input would cost its migrations each time): requests
  // see what earlier inputs stored, as a real server's do.
  static Api api;
  std::string_view rest = as_text(data, size);
  for (int n = 0; n < 4 && !rest.empty(); ++n) {
    http::request_parser<http::string_body> parser;
    parser.header_limit(16 << 10);
    parser.body_limit(1 << 20);
    parser.eager(true);
    boost::beast::error_code ec;
    while (!parser.is_done() && !rest.empty()) {
      const std::size_t used = parser.put(boost::asio::buffer(rest.data(), rest.size()), ec);
      rest.remove_prefix(std::min(used, rest.size()));
      if (ec || used == 0) break;
    }
    if (ec == http::error::need_more || (!ec && !parser.is_done())) {
      ec = {};
      parser.put_eof(ec);
    }
    if (ec || !parser.is_done()) return 0;  // answered 400, 413 or 431 without the handler
    BeastRequest& req = parser.get();
    const bool head = req.method() == http::verb::head;
    const bool keep_alive = req.keep_alive();
    const unsigned version = req.version();
    std::optional<Request> r = from_beast(req);
    if (!r) continue;
    Response response;
    try {
      response = api.answer(*r);
    } catch (const std::exception& e) {
      check(false, std::string("an exception escaped dispatch: ") + e.what());
    }
    check(response.status >= 100 && response.status <= 599, "an answer's status is not an HTTP status");
    // docs/reliability.md: bad input gets a 4xx, never a 5xx (503 is the database's "retry later").
    check(response.status != 500, "a 500 answer (the log line above says which error): " + r->method + " " + r->path);
    check_wire(to_beast(response, version, keep_alive, head), head);
    if (!keep_alive) break;
  }
  return 0;
}

}  // namespace scree::fuzz
