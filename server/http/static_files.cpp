#include "http/static_files.hpp"

#include <array>
#include <utility>

#include "util/sha256.hpp"

namespace scree::server {

namespace {

constexpr std::array<std::pair<std::string_view, std::string_view>, 11> kTypes{{
    {".html", "text/html; charset=utf-8"},
    {".js", "text/javascript; charset=utf-8"},
    {".mjs", "text/javascript; charset=utf-8"},
    {".css", "text/css; charset=utf-8"},
    {".json", "application/json"},
    {".svg", "image/svg+xml"},
    {".png", "image/png"},
    {".ico", "image/x-icon"},
    {".txt", "text/plain; charset=utf-8"},
    {".webmanifest", "application/manifest+json"},
    {".woff2", "font/woff2"},
}};

}  // namespace

std::string content_type_for(std::string_view file_name) {
  for (const auto& [extension, type] : kTypes)
    if (file_name.ends_with(extension)) return std::string(type);
  return "application/octet-stream";
}

StaticFile make_static_file(std::string_view file_name, std::string_view bytes) {
  // Appended piece by piece: GCC 12 at -O3 warns falsely (-Wrestrict) on '"' + string + '"'.
  std::string etag(1, '"');
  etag.append(sha256_hex(bytes), 0, 32).push_back('"');
  return {content_type_for(file_name), std::move(etag), bytes};
}

Response static_file_response(const Request& request, const StaticFile& file) {
  Response r;
  if (request.if_none_match(file.etag)) {
    r.status = 304;
    r.content_type.clear();
  } else {
    r.content_type = file.content_type;
    r.body = std::string(file.bytes);
  }
  r.with_header("ETag", file.etag)
      .with_header("Cache-Control", "no-cache")
      .with_header("X-Content-Type-Options", "nosniff");
  return r;
}

}  // namespace scree::server
