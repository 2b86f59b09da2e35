#pragma once
// Serving fixed files (the embedded web front-end): the Content-Type from the file name, a strong
// ETag from the content, and conditional GET (If-None-Match gives 304).
#include <string>
#include <string_view>

#include "http/message.hpp"

namespace scree::server {

// The media type for a file name by its extension (text types with charset=utf-8);
// application/octet-stream for unknown extensions.
std::string content_type_for(std::string_view file_name);

struct StaticFile {
  std::string content_type;
  std::string etag;        // quoted, from the content's hash
  std::string_view bytes;  // outlives the route (embedded in the binary)
};

StaticFile make_static_file(std::string_view file_name, std::string_view bytes);

// 200 with the file, or 304 when the request's If-None-Match matches. Browsers revalidate on
// every use (Cache-Control: no-cache), so a new server version is picked up at once while
// unchanged files cost one 304 round trip.
Response static_file_response(const Request& request, const StaticFile& file);

}  // namespace scree::server
