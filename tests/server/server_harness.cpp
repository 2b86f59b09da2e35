#include "server_harness.hpp"

#include <boost/asio/connect.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <cctype>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <thread>

namespace scree::server::test {

namespace {

HttpReply http_once(int port, const std::string& method, const std::string& target, const std::string& body,
                    const std::map<std::string, std::string>& headers) {
  namespace beast = boost::beast;
  namespace bhttp = beast::http;
  boost::asio::io_context ioc;
  boost::asio::ip::tcp::socket socket(ioc);
  socket.connect({boost::asio::ip::make_address("127.0.0.1"), static_cast<unsigned short>(port)});
  bhttp::request<bhttp::string_body> req{bhttp::string_to_verb(method), target, 11};
  req.set(bhttp::field::host, "127.0.0.1");
  for (const auto& [k, v] : headers) req.set(k, v);
  req.body() = body;
  if (!body.empty() || method == "POST" || method == "PUT") req.prepare_payload();
  bhttp::write(socket, req);
  beast::flat_buffer buffer;
  bhttp::response_parser<bhttp::string_body> parser;
  parser.body_limit(1u << 30);
  if (method == "HEAD") parser.skip(true);
  bhttp::read(socket, buffer, parser);
  const auto& res = parser.get();
  HttpReply reply;
  reply.status = static_cast<int>(res.result_int());
  for (const auto& f : res) {
    std::string name(f.name_string());
    for (char& ch : name) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
    reply.headers[name] = std::string(f.value());
  }
  reply.body = res.body();
  beast::error_code ec;
  socket.shutdown(boost::asio::ip::tcp::socket::shutdown_both, ec);
  return reply;
}

}  // namespace

// Idempotent requests (GET, HEAD, DELETE) are retried once when the connection is reset, as
// HTTP clients may (RFC 9110 section 9.2.2); the retry is printed so that it stays visible. On a
// heavily loaded machine a reset was seen about once in a hundred runs of the concurrency test,
// with the server still running and answering; POST is never retried.
HttpReply http(int port, const std::string& method, const std::string& target, const std::string& body,
               const std::map<std::string, std::string>& headers) {
  const bool idempotent = method == "GET" || method == "HEAD" || method == "DELETE";
  try {
    return http_once(port, method, target, body, headers);
  } catch (const boost::system::system_error& e) {
    const auto code = e.code();
    const bool reset = code == boost::asio::error::connection_reset || code == boost::asio::error::broken_pipe ||
                       code == boost::beast::http::error::end_of_stream || code == boost::asio::error::eof;
    if (!idempotent || !reset) throw;
    std::cerr << "http harness: " << method << " " << target << ": " << e.what() << "; retrying once\n";
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    return http_once(port, method, target, body, headers);
  }
}

HttpReply post_json(int port, const std::string& target, const nlohmann::json& body,
                    std::map<std::string, std::string> headers) {
  headers.emplace("Content-Type", "application/json");
  return http(port, "POST", target, body.dump(), headers);
}

nlohmann::json tiny_spec(const std::string& name, const std::vector<std::string>& tags, double end_time_s,
                         double large_mass_kg) {
  std::ifstream in(std::string(SCREE_EXAMPLES_DIR) + "/quick/phi_33.json");
  nlohmann::json spec = nlohmann::json::parse(in);
  spec["name"] = name;
  spec["tags"] = tags;
  spec["run"]["end_time_s"] = end_time_s;
  spec["run"]["settle_max_time_s"] = 0.2;
  spec["species"][0]["mass_kg"] = large_mass_kg;
  return spec;
}

nlohmann::json tiny_spec_flowing(const std::string& name, double end_time_s) {
  nlohmann::json spec = tiny_spec(name, {}, end_time_s);
  spec["run"]["at_rest"]["min_time_s"] = end_time_s;
  return spec;
}

std::string sleeping_sim(const TempDir& dir) {
  const auto path = dir.path() / "sleeping-sim";
  std::ofstream(path) << "#!/bin/sh\ntrap '' TERM\nwhile :; do sleep 0.05; done\n";
  std::filesystem::permissions(path, std::filesystem::perms::owner_all);
  return path.string();
}

nlohmann::json wait_for_status(int port, long long id, const std::vector<std::string>& statuses, double timeout_s) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  nlohmann::json job;
  for (;;) {
    const HttpReply r = http(port, "GET", "/v1/jobs/" + std::to_string(id));
    if (r.status == 200) {
      job = r.json();
      for (const auto& s : statuses)
        if (job["status"] == s) return job;
    }
    if (std::chrono::steady_clock::now() > deadline) return job;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
}

}  // namespace scree::server::test
