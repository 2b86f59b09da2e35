#pragma once
// The conversions between Beast's messages and the server's own (message.hpp), apart from the
// sockets, so that raw request bytes can be parsed and answered without a connection (the HTTP
// fuzz harness, fuzz/http_fuzz.cpp, does so).
#include <optional>

#include <boost/beast/http/message.hpp>
#include <boost/beast/http/string_body.hpp>

#include "http/message.hpp"

namespace scree::server {

using BeastRequest = boost::beast::http::request<boost::beast::http::string_body>;
using BeastResponse = boost::beast::http::response<boost::beast::http::string_body>;

// Method, headers (names lower-cased; repeated fields joined with ", "), body (moved out of
// `req`) and the decoded target; nullopt for a malformed target.
std::optional<Request> from_beast(BeastRequest& req);

// The response as sent: Server and Content-Type headers, keep-alive, the payload prepared; for
// HEAD the body is dropped and Content-Length kept.
BeastResponse to_beast(const Response& r, unsigned version, bool keep_alive, bool head);

}  // namespace scree::server
