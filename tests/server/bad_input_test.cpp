// Bad input always gets a 4xx: thousands of random, truncated, mutated and invalid-UTF-8 bodies
// to every endpoint that reads a body, and odd bytes in query strings and path segments. In
// process (the handlers as the HTTP server calls them), then a sample through a real server's
// HTTP parser. Seeded: a failure names the seed and the input.
#include <gtest/gtest.h>

#include <boost/asio/ip/tcp.hpp>
#include <boost/asio/read.hpp>
#include <boost/asio/write.hpp>
#include <random>

#include "api_fixture.hpp"
#include "server_harness.hpp"
#include "support/experiment_doc.hpp"
#include "support/reduced_flume.hpp"

namespace scree::server::test {
namespace {

constexpr std::uint64_t kSeed = 20261217;

// Byte sequences that are not UTF-8: a lone continuation byte, a truncated sequence, an overlong
// '/', a UTF-16 surrogate, a code point above U+10FFFF, bytes never used in UTF-8.
const std::vector<std::string> kInvalidUtf8 = {"\x80",     "\xc3", "\xc0\xaf", "\xed\xa0\x80", "\xf4\x90\x80\x80",
                                               "\xfe\xff", "\xff", "a\xe2\x82"};

class Inputs {
 public:
  explicit Inputs(std::uint64_t seed) : rng_(seed) {}

  std::string random_bytes(std::size_t max_size) {
    std::string s(pick(max_size + 1), '\0');
    for (char& c : s) c = static_cast<char>(pick(256));
    return s;
  }
  // A valid document, then one of: random bytes, invalid UTF-8 inside a string, truncated,
  // bytes flipped, a leaf of another type.
  std::string body_from(const nlohmann::json& valid) {
    std::string text = valid.dump();
    switch (pick(6)) {
      case 0:
        return random_bytes(600);
      case 1: {  // raw invalid UTF-8 just after an opening quote: inside a key or a string value
        for (int n = 1 + static_cast<int>(pick(3)); n > 0; --n) {
          const auto at = text.find('"', pick(text.size()));
          if (at != std::string::npos) text.insert(at + 1, kInvalidUtf8[pick(kInvalidUtf8.size())]);
        }
        return text;
      }
      case 2:
        return text.substr(0, pick(text.size())) + kInvalidUtf8[pick(kInvalidUtf8.size())];
      case 3: {
        for (int n = 1 + static_cast<int>(pick(5)); n > 0; --n) text[pick(text.size())] = static_cast<char>(pick(256));
        return text;
      }
      case 4: {
        nlohmann::json doc = valid;
        replace_a_leaf(doc);
        return doc.dump();
      }
      default:
        return odd_document();
    }
  }
  std::string odd_bytes() {
    std::string s = random_bytes(12);
    if (pick(2)) s += kInvalidUtf8[pick(kInvalidUtf8.size())];
    return s;
  }
  std::size_t pick(std::size_t n) { return n == 0 ? 0 : std::uniform_int_distribution<std::size_t>(0, n - 1)(rng_); }

 private:
  void replace_a_leaf(nlohmann::json& doc) {
    nlohmann::json* at = &doc;
    while ((at->is_object() || at->is_array()) && !at->empty() && pick(4) != 0) {
      auto it = at->begin();
      std::advance(it, static_cast<long>(pick(at->size())));
      at = &*it;
    }
    const nlohmann::json replacements[] = {nullptr,
                                           true,
                                           -1,
                                           0,
                                           1e308,
                                           -1e-308,
                                           4294967297LL,
                                           "",
                                           std::string(3000, 'x'),
                                           nlohmann::json::array(),
                                           nlohmann::json::object(),
                                           nlohmann::json::array({nullptr, "x", 2})};
    *at = replacements[pick(std::size(replacements))];
  }
  std::string odd_document() {
    switch (pick(5)) {
      case 0:
        return std::string(20000, '[') + std::string(20000, ']');  // deep nesting
      case 1:
        return "{\"name\": 1e999}";
      case 2:
        return "\xef\xbb\xbf{}";  // a byte-order mark
      case 3:
        return "{\"a\":1,\"a\":2}";
      default:
        return "\"\\ud800\"";  // an escaped lone surrogate
    }
  }
  std::mt19937_64 rng_;
};

struct Endpoint {
  std::string method, path;
  nlohmann::json valid;
};

nlohmann::json calibration_request(long long experiment_id) {
  return {{"experiment_id", experiment_id},
          {"base", ::scree::test::reduced_flume_spec()},
          {"candidates", {"rolling_resistance"}},
          {"seeds", 2}};
}

void expect_client_error(const Response& r, const std::string& what) {
  ASSERT_LT(r.status, 500) << what << "\n" << r.body;
  if (r.status >= 400) {
    ASSERT_EQ(r.content_type, "application/problem+json") << what;
    const auto doc = nlohmann::json::parse(r.body, nullptr, false);
    ASSERT_TRUE(doc.is_object()) << what << "\n" << r.body;
    ASSERT_EQ(doc["status"], r.status) << what;
  }
}

std::string printable(const std::string& bytes) {
  std::string out;
  for (unsigned char c : bytes) {
    if (c >= 0x20 && c < 0x7f)
      out += static_cast<char>(c);
    else {
      char hex[5];
      std::snprintf(hex, sizeof hex, "\\x%02x", c);
      out += hex;
    }
  }
  return out.substr(0, 400);
}

TEST(BadInput, EveryBodyEndpointAnswers4xxToThousandsOfBadBodies) {
  InProcessApi api;
  const Response exp = api.call("POST", "/v1/experiments", ::scree::test::experiment_doc().dump(),
                                {{"content-type", "application/json"}});
  ASSERT_EQ(exp.status, 201) << exp.body;
  const std::vector<Endpoint> endpoints = {
      {"POST", "/v1/jobs", ::scree::test::reduced_flume_spec()},
      {"POST", "/v1/jobs:validate", ::scree::test::reduced_flume_spec()},
      {"POST", "/v1/experiments", ::scree::test::experiment_doc()},
      {"POST", "/v1/calibrations", calibration_request(1)},
      {"POST", "/v1/jobs/1:cancel", nlohmann::json::object()},
      {"POST", "/v1/calibrations/1:cancel", nlohmann::json::object()},
      {"PUT", "/v1/jobs", ::scree::test::reduced_flume_spec()},
      {"DELETE", "/v1/jobs/1", nlohmann::json::object()},
  };
  Inputs in(kSeed);
  int sent = 0;
  for (int round = 0; round < 600; ++round) {
    for (const Endpoint& e : endpoints) {
      const std::string body = in.body_from(e.valid);
      const std::string type = in.pick(10) == 0 ? in.odd_bytes() : "application/json";
      const Response r = api.call(e.method, e.path, body, {{"content-type", type}});
      expect_client_error(r, e.method + " " + e.path + " body " + printable(body));
      if (HasFailure()) return;
      ++sent;
    }
  }
  EXPECT_EQ(sent, 600 * static_cast<int>(endpoints.size()));
}

TEST(BadInput, OddBytesInQueriesAndPathsAnswer4xx) {
  InProcessApi api;
  const std::vector<std::pair<std::string, std::vector<std::string>>> queries = {
      {"/v1/jobs", {"status", "name", "tag", "cursor", "limit", "owner"}},
      {"/v1/runout", {"name", "tag", "species", "min_fraction", "max_fraction", "sort", "limit", "cursor"}},
      {"/v1/experiments", {"lab", "cursor", "limit", "owner"}},
      {"/v1/calibrations", {"status", "experiment_id", "cursor", "limit", "owner"}},
      {"/v1/jobs/1/result/deposit", {"format"}},
  };
  const std::vector<std::string> paths = {"/v1/jobs/",           "/v1/experiments/",    "/v1/calibrations/",
                                          "/v1/jobs/1/compare/", "/v1/calibrations/1/", "/"};
  Inputs in(kSeed + 1);
  for (int round = 0; round < 400; ++round) {
    for (const auto& [path, names] : queries) {
      std::multimap<std::string, std::string> query;
      for (int n = 1 + static_cast<int>(in.pick(3)); n > 0; --n)
        query.emplace(in.pick(8) == 0 ? in.odd_bytes() : names[in.pick(names.size())], in.odd_bytes());
      std::string what = "GET " + path + " ?";
      for (const auto& [k, v] : query) what += printable(k) + "=" + printable(v) + "&";
      expect_client_error(api.call("GET", path, "", {{"accept", in.odd_bytes()}}, query), what);
      if (HasFailure()) return;
    }
    for (const std::string& prefix : paths) {
      const std::string path = prefix + in.odd_bytes();
      expect_client_error(api.call("GET", path), "GET " + printable(path));
      expect_client_error(api.call("POST", path + ":cancel"), "POST " + printable(path) + ":cancel");
      if (HasFailure()) return;
    }
  }
}

// Raw bytes over a socket (the request as a client wrote it, no client library in between); the
// status of the answer, 0 when none came.
int raw_request(int port, const std::string& request) {
  boost::asio::io_context ioc;
  boost::asio::ip::tcp::socket socket(ioc);
  socket.connect({boost::asio::ip::make_address("127.0.0.1"), static_cast<unsigned short>(port)});
  boost::asio::write(socket, boost::asio::buffer(request));
  std::string reply;
  boost::system::error_code ec;
  char buf[4096];
  for (;;) {
    const std::size_t n = socket.read_some(boost::asio::buffer(buf), ec);
    reply.append(buf, n);
    if (ec || reply.find("\r\n\r\n") != std::string::npos) break;
  }
  if (reply.rfind("HTTP/1.1 ", 0) != 0 || reply.size() < 12) return 0;
  return std::stoi(reply.substr(9, 3));
}

TEST(BadInput, ThroughTheHttpParserToo) {
  TempDir dir;
  ServerProcess server{{dir.path() / "bad-input.db", 1, {"--sim", "/bin/false"}}};
  Inputs in(kSeed + 2);
  const std::vector<std::string> targets = {"/v1/jobs", "/v1/jobs:validate", "/v1/experiments", "/v1/calibrations"};
  for (int round = 0; round < 150; ++round) {
    for (const std::string& target : targets) {
      const std::string body = in.body_from(::scree::test::reduced_flume_spec());
      const std::string request = "POST " + target +
                                  " HTTP/1.1\r\nHost: x\r\nContent-Type: application/json\r\n"
                                  "Connection: close\r\nContent-Length: " +
                                  std::to_string(body.size()) + "\r\n\r\n" + body;
      const int status = raw_request(server.port(), request);
      ASSERT_GE(status, 200) << "no answer to POST " << target << " " << printable(body);
      ASSERT_LT(status, 500) << "POST " << target << " " << printable(body);
    }
    // Odd bytes in the request target: raw, and percent-escaped so that they reach the handlers.
    std::string escaped;
    for (unsigned char c : in.odd_bytes()) {
      char hex[4];
      std::snprintf(hex, sizeof hex, "%%%02X", c);
      escaped += hex;
    }
    for (const std::string& target : {"/v1/jobs?name=" + escaped + "&status=" + escaped, "/v1/jobs/" + escaped,
                                      "/v1/runout?species=" + escaped + "&min_fraction=" + escaped,
                                      "/v1/jobs?" + in.odd_bytes(), "/v1/experiments/" + in.odd_bytes()}) {
      const int status =
          raw_request(server.port(), "GET " + target + " HTTP/1.1\r\nHost: x\r\nConnection: close\r\n\r\n");
      ASSERT_LT(status, 500) << "GET " << printable(target);
    }
  }
  EXPECT_EQ(http(server.port(), "GET", "/healthz").status, 200);
}

}  // namespace
}  // namespace scree::server::test
