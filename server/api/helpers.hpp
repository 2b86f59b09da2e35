#pragma once
// Small pieces the endpoint files share: JSON responses, body and query checks.
#include <cstdint>
#include <optional>
#include <string>
#include <variant>

#include <nlohmann/json.hpp>

#include "http/message.hpp"

namespace scree::server {

Response json_response(int status, const nlohmann::json& body);

// A positive decimal id, or nullopt.
std::optional<std::int64_t> parse_id(const std::string& text);

// The body as JSON, or the 415 (content type is not JSON) / 400 (malformed) problem.
std::variant<nlohmann::json, Response> json_body(const Request& request);

// ?limit=: default when absent; the 400 problem when not an integer in [1, max].
std::variant<int, Response> limit_param(const Request& request, int default_limit, int max_limit);

// An optional number query parameter; the 400 problem when present but not a finite number.
std::variant<std::optional<double>, Response> number_param(const Request& request, const std::string& name);

// True when the client asked for CSV (Accept: text/csv, or ?format=csv).
bool wants_csv(const Request& request);

// Whether an If-None-Match header matches the ETag (a list or "*").
bool etag_matches(const Request& request, const std::string& etag);

// The empty 304 answer to a conditional GET whose If-None-Match matched `etag`.
Response not_modified(const std::string& etag);

}  // namespace scree::server
