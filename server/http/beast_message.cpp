#include "http/beast_message.hpp"

#include <cctype>
#include <string>

#include "http/url.hpp"

namespace scree::server {

namespace http = boost::beast::http;

std::optional<Request> from_beast(BeastRequest& req) {
  Request r;
  r.method = std::string(req.method_string());
  for (const auto& field : req) {
    std::string name(field.name_string());
    for (char& c : name) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    auto [it, inserted] = r.headers.emplace(name, std::string(field.value()));
    if (!inserted) it->second += ", " + std::string(field.value());
  }
  auto target = parse_target(req.target());
  if (!target) return std::nullopt;
  r.body = std::move(req.body());
  r.path = std::move(target->path);
  r.query = std::move(target->query);
  return r;
}

BeastResponse to_beast(const Response& r, unsigned version, bool keep_alive, bool head) {
  BeastResponse res{static_cast<http::status>(r.status), version};
  res.set(http::field::server, "scree-server");
  if (!r.content_type.empty()) res.set(http::field::content_type, r.content_type);
  for (const auto& [name, value] : r.headers) res.set(name, value);
  res.keep_alive(keep_alive);
  res.body() = r.body;
  res.prepare_payload();
  if (head) {
    const auto length = res.body().size();
    res.body().clear();
    res.content_length(length);
  }
  return res;
}

}  // namespace scree::server
