#pragma once
// The server's own view of an HTTP exchange, independent of Beast: handlers are pure functions
// from a Request (and the application context) to a Response, so they can be tested directly.
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace scree::server {

// Who sent a request, as the access check found from its API key.
struct Caller {
  std::string key_sha256;  // as in the keys file
  std::string name;        // the key's name, e.g. the lab
  bool admin = false;      // may change anyone's work
};

struct Request {
  std::string method;                             // "GET", "POST", ...
  std::string path;                               // percent-decoded, without the query
  std::multimap<std::string, std::string> query;  // decoded query parameters
  std::map<std::string, std::string> headers;     // names lower-cased
  std::string body;
  std::map<std::string, std::string> params;  // path parameters, filled by the router
  std::string route;                          // the matched route pattern (for metrics)
  std::optional<Caller> caller;  // filled by dispatch when a valid key came; none when the server runs open

  // The header's value, or nullopt; `name` must be lower-case.
  std::optional<std::string> header(const std::string& name) const;
  // The first value of a query parameter, or nullopt.
  std::optional<std::string> query_value(const std::string& name) const;
  // Whether If-None-Match matches `etag`: "*", or a comma-separated list of (possibly weak) ETags
  // one of which is `etag` (a conditional GET, answered 304).
  bool if_none_match(std::string_view etag) const;
};

struct Response {
  int status = 200;
  std::string content_type = "application/json";
  std::vector<std::pair<std::string, std::string>> headers;  // extra headers
  std::string body;

  Response& with_header(std::string name, std::string value) {
    headers.emplace_back(std::move(name), std::move(value));
    return *this;
  }
};

}  // namespace scree::server
