#pragma once
// Maps (method, path) to a handler. Patterns are '/'-separated segments: literals, "{name}"
// (one segment, captured) or "{name}:verb" (a captured segment followed by ":verb", as in
// /v1/jobs/{id}:cancel). An unknown path gives 404; a known path with another method 405 + Allow.
#include <functional>
#include <string>
#include <vector>

#include "http/message.hpp"

namespace scree::server {

// Who may call a route when the server has API keys (roles are ordered read < submit < admin).
enum class Access { open, read, submit, admin };

using Handler = std::function<Response(const Request&)>;

struct Route {
  std::string method;
  std::string pattern;
  Access access = Access::open;
  Handler handler;
};

struct Match {
  const Route* route = nullptr;  // null: no route for this method
  std::map<std::string, std::string> params;
  std::vector<std::string> allowed_methods;  // for 405, when the path matched other methods
};

class Router {
 public:
  void add(std::string method, std::string pattern, Access access, Handler handler);
  Match match(const std::string& method, const std::string& path) const;

 private:
  std::vector<Route> routes_;
};

// Matches one pattern against a path, filling params; false if it does not match.
bool match_pattern(const std::string& pattern, const std::string& path, std::map<std::string, std::string>& params);

}  // namespace scree::server
