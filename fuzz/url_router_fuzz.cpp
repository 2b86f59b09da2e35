// Request targets and routing: the input is a method selector byte and a request target. It is
// split and percent-decoded (parse_target), then matched against the server's route table (the
// patterns of server/api/*_api.cpp) and, read as "pattern\npath", through match_pattern.
// Invariants: a decoded target, encoded again, decodes to the same path and query; a matched
// pattern with its parameters put back is the path; the router answers a route for the method
// (HEAD as GET) and never an empty parameter.
#include <array>
#include <string>

#include "fuzz_check.hpp"
#include "http/router.hpp"
#include "http/url.hpp"
#include "targets.hpp"

namespace scree::fuzz {

namespace {

using server::Router;

Router route_table() {
  Router r;
  const server::Handler none = [](const server::Request&) { return server::Response{}; };
  for (const auto& [method, pattern] :
       std::array<std::pair<const char*, const char*>, 28>{{{"DELETE", "/v1/calibrations/{id}"},
                                                            {"DELETE", "/v1/jobs/{id}"},
                                                            {"GET", "/healthz"},
                                                            {"GET", "/metrics"},
                                                            {"GET", "/v1/calibrations"},
                                                            {"GET", "/v1/calibrations/{id}"},
                                                            {"GET", "/v1/calibrations/{id}/jobs"},
                                                            {"GET", "/v1/calibrations/{id}/report"},
                                                            {"GET", "/v1/calibrations/{id}/report.md"},
                                                            {"GET", "/v1/experiments"},
                                                            {"GET", "/v1/experiments/{id}"},
                                                            {"GET", "/v1/jobs"},
                                                            {"GET", "/v1/jobs/{id}"},
                                                            {"GET", "/v1/jobs/{id}/compare/{experiment_id}"},
                                                            {"GET", "/v1/jobs/{id}/result"},
                                                            {"GET", "/v1/jobs/{id}/result/deposit"},
                                                            {"GET", "/v1/jobs/{id}/result/series"},
                                                            {"GET", "/v1/jobs/{id}/result/stations"},
                                                            {"GET", "/v1/openapi.json"},
                                                            {"GET", "/v1/runout"},
                                                            {"GET", "/v1/schemas/experiment.json"},
                                                            {"GET", "/v1/schemas/job.json"},
                                                            {"POST", "/v1/calibrations"},
                                                            {"POST", "/v1/calibrations/{id}:cancel"},
                                                            {"POST", "/v1/experiments"},
                                                            {"POST", "/v1/jobs"},
                                                            {"POST", "/v1/jobs/{id}:cancel"},
                                                            {"POST", "/v1/jobs:validate"}}})
    r.add(method, pattern, server::Access::open, none);
  return r;
}

std::string encode(std::string_view s, bool in_query) {
  static constexpr char hex[] = "0123456789ABCDEF";
  std::string out;
  for (unsigned char c : s) {
    const bool plain = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '-' ||
                       c == '.' || c == '_' || c == '~' || (!in_query && c == '/');
    if (plain) {
      out.push_back(static_cast<char>(c));
    } else {
      out.push_back('%');
      out.push_back(hex[c >> 4]);
      out.push_back(hex[c & 15]);
    }
  }
  return out;
}

// The pattern with each "{name}" replaced by its parameter.
std::string substitute(const std::string& pattern, const std::map<std::string, std::string>& params) {
  std::string out;
  for (std::size_t i = 0; i < pattern.size();) {
    const auto close = pattern.find('}', i);
    const bool starts_segment = i == 0 || pattern[i - 1] == '/';
    const auto slash = pattern.find('/', i);
    if (pattern[i] == '{' && starts_segment && close != std::string::npos &&
        (slash == std::string::npos || close < slash)) {
      const auto it = params.find(pattern.substr(i + 1, close - i - 1));
      if (it == params.end()) return "(parameter missing)";
      out += it->second;
      i = close + 1;
    } else {
      out.push_back(pattern[i++]);
    }
  }
  return out;
}

void check_target(std::string_view target) {
  const auto parsed = server::parse_target(target);
  if (!parsed) return;
  std::string again = encode(parsed->path, false);
  if (again.empty() || again.front() != '/') return;  // parse_target wants a leading '/'
  char sep = '?';
  for (const auto& [key, value] : parsed->query) {
    again += sep + encode(key, true) + "=" + encode(value, true);
    sep = '&';
  }
  const auto reparsed = server::parse_target(again);
  check(reparsed && reparsed->path == parsed->path, "parse_target: the re-encoded path decodes to another path");
  // Pairs with an empty key and value ("=") are kept; "&&" (no pair) is skipped; so compare only
  // when every pair has a key or a value.
  bool comparable = true;
  for (const auto& [key, value] : parsed->query) comparable = comparable && !(key.empty() && value.empty());
  if (comparable)
    check(reparsed->query == parsed->query, "parse_target: the re-encoded query decodes to another query");
}

void check_route(const Router& router, const std::string& method, const std::string& path) {
  const server::Match m = router.match(method, path);
  if (m.route) {
    check(m.route->method == method || (method == "HEAD" && m.route->method == "GET"),
          "router: a route of another method");
    check(substitute(m.route->pattern, m.params) == path, "router: pattern and parameters do not give the path back");
    for (const auto& [name, value] : m.params) check(!value.empty(), "router: an empty path parameter");
  }
}

}  // namespace

int url_router(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  static constexpr std::array<const char*, 6> methods = {"GET", "HEAD", "POST", "DELETE", "PUT", "PATCH"};
  const std::string method = methods[data[0] % methods.size()];
  const std::string_view rest = as_text(data + 1, size - 1);
  check_target(rest);
  const Router router = route_table();
  if (const auto target = server::parse_target(rest)) check_route(router, method, target->path);
  for (bool plus : {false, true}) {
    const auto decoded = server::percent_decode(rest, plus);
    if (rest.find('%') == std::string_view::npos && (!plus || rest.find('+') == std::string_view::npos))
      check(decoded && *decoded == rest, "percent_decode changed text without escapes");
    if (decoded) check(decoded->size() <= rest.size(), "percent_decode made the text longer");
  }
  const auto newline = rest.find('\n');
  if (newline != std::string_view::npos) {
    const std::string pattern(rest.substr(0, newline)), path(rest.substr(newline + 1));
    std::map<std::string, std::string> params;
    if (server::match_pattern(pattern, path, params) && pattern.find('{') == std::string::npos)
      check(pattern == path, "match_pattern: a literal pattern matched another path");
  }
  return 0;
}

}  // namespace scree::fuzz
