#include "http_client.hpp"

#include <curl/curl.h>

#include <cmath>
#include <cstdio>
#include <new>

#include "errors.hpp"
#include "unique_handle.hpp"

namespace scree::client {

namespace {

using Easy = UniqueHandle<CURL, curl_easy_cleanup>;
using HeaderList = UniqueHandle<curl_slist, curl_slist_free_all>;

constexpr std::size_t kMaxBodyBytes = std::size_t{1} << 30;  // results of big runs are large

struct Received {
  std::string body;
  bool too_large = false;
};

std::size_t receive(char* data, std::size_t size, std::size_t count, void* user) {
  auto& received = *static_cast<Received*>(user);
  const std::size_t bytes = size * count;
  if (received.body.size() + bytes > kMaxBodyBytes) {
    received.too_large = true;
    return 0;  // anything but `bytes` makes curl stop with CURLE_WRITE_ERROR
  }
  received.body.append(data, bytes);
  return bytes;
}

void append(HeaderList& list, const std::string& line) {
  curl_slist* head = curl_slist_append(list.get(), line.c_str());
  if (head == nullptr) throw std::bad_alloc();
  static_cast<void>(list.release());  // `head` is the same list, grown (or a new one)
  list.reset(head);
}

template <typename T>
void set(CURL* easy, CURLoption option, T value) {
  if (const CURLcode code = curl_easy_setopt(easy, option, value); code != CURLE_OK)
    throw CliError(exit_other, std::string("libcurl refused an option: ") + curl_easy_strerror(code));
}

void set_method(CURL* easy, const std::string& method, const std::string& body) {
  if (method == "GET" && body.empty()) return set(easy, CURLOPT_HTTPGET, 1L);
  if (method != "POST") set(easy, CURLOPT_CUSTOMREQUEST, method.c_str());
  if (method == "POST" || !body.empty()) {
    set(easy, CURLOPT_POSTFIELDS, body.c_str());
    set(easy, CURLOPT_POSTFIELDSIZE_LARGE, static_cast<curl_off_t>(body.size()));
  }
}

// The whole exchange (connecting, TLS, sending, the server's work, receiving) within the
// timeout: a silent or trickling server and a stalled link all end there, to the millisecond.
// curl's low-speed limit is not used: it averages over the last seconds, so a request that
// sent a body first would end seconds late.
void set_limits(CURL* easy, double timeout_s) {
  const long timeout_ms = static_cast<long>(std::ceil(timeout_s * 1000.0));
  set(easy, CURLOPT_CONNECTTIMEOUT_MS, timeout_ms);
  set(easy, CURLOPT_TIMEOUT_MS, timeout_ms);
}

void set_tls(CURL* easy, const TransportOptions& transport) {
  if (!transport.ca_file.empty()) set(easy, CURLOPT_CAINFO, transport.ca_file.c_str());
  if (transport.insecure) {
    set(easy, CURLOPT_SSL_VERIFYPEER, 0L);
    set(easy, CURLOPT_SSL_VERIFYHOST, 0L);
  }
}

std::string seconds_text(double s) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g s", s);
  return buf;
}

struct Progress {
  bool connected = false;
  curl_off_t received_bytes = 0;
};

// The UnreachableError (exit 3) for a failed transfer, with curl's own account of it.
[[noreturn]] void fail(CURLcode code, const std::string& detail, Progress progress, const std::string& url,
                       double timeout_s) {
  const std::string reason = detail.empty() ? curl_easy_strerror(code) : detail;
  switch (code) {
    case CURLE_COULDNT_RESOLVE_HOST:
    case CURLE_COULDNT_CONNECT:
      throw UnreachableError("server unreachable at " + url + ": " + reason +
                             " (is scree-server running? set --server or SCREE_SERVER)");
    case CURLE_OPERATION_TIMEDOUT:
      if (!progress.connected)
        throw UnreachableError("server unreachable at " + url + ": no connection within --timeout " +
                               seconds_text(timeout_s) + " (" + reason + ")");
      if (progress.received_bytes > 0)
        throw UnreachableError("server at " + url + " did not answer within --timeout " + seconds_text(timeout_s) +
                               ": " + std::to_string(progress.received_bytes) +
                               " bytes received (a larger --timeout allows larger or slower answers)");
      throw UnreachableError("server at " + url + " did not answer within --timeout " + seconds_text(timeout_s) + ": " +
                             reason);
    case CURLE_PEER_FAILED_VERIFICATION:
    case CURLE_SSL_CONNECT_ERROR:
    case CURLE_SSL_CACERT_BADFILE:
    case CURLE_SSL_CERTPROBLEM:
    case CURLE_SSL_CIPHER:
      throw UnreachableError("no TLS connection to " + url + ": " + reason +
                             " (a server certificate from a private CA: --ca-file FILE or SCREE_CA_FILE)");
    default:
      throw UnreachableError("server at " + url + " did not answer: " + reason);
  }
}

}  // namespace

HttpClient::HttpClient(std::string server_url, std::string api_key, TransportOptions transport)
    : url_text_(std::move(server_url)),
      url_(parse_server_url(url_text_)),
      api_key_(std::move(api_key)),
      transport_(std::move(transport)) {}

HttpResponse HttpClient::request(const std::string& method, const std::string& target, const std::string& body,
                                 const std::string& accept) const {
  const Easy easy(curl_easy_init());  // initialises libcurl on first use
  if (!easy) throw CliError(exit_other, "libcurl could not start a request");
  HeaderList headers;
  append(headers, "Accept: " + accept);
  if (!api_key_.empty()) append(headers, "Authorization: Bearer " + api_key_);
  if (!body.empty()) append(headers, "Content-Type: application/json");
  append(headers, "Expect:");  // no 100-continue round trip before a body
  const std::string url = url_.base() + target;
  char error[CURL_ERROR_SIZE] = "";
  Received received;
  CURL* e = easy.get();
  set(e, CURLOPT_URL, url.c_str());  // curl sends "Host: host:port" unless the port is the scheme's default
  set(e, CURLOPT_PROTOCOLS_STR, "http,https");
  set(e, CURLOPT_PROXY, "");  // straight to the server: proxy variables in the environment are not used
  set(e, CURLOPT_NOSIGNAL, 1L);
  set(e, CURLOPT_USERAGENT, "scree-client");
  set(e, CURLOPT_HTTPHEADER, headers.get());
  set(e, CURLOPT_ERRORBUFFER, error);
  set(e, CURLOPT_WRITEFUNCTION, receive);
  set(e, CURLOPT_WRITEDATA, &received);
  set_method(e, method, body);
  set_limits(e, transport_.timeout_s);
  set_tls(e, transport_);

  if (const CURLcode code = curl_easy_perform(e); code != CURLE_OK) {
    if (received.too_large)
      throw CliError(exit_other, "the answer of " + url_text_ + target + " is larger than 1 GiB; not read further");
    curl_off_t connect_us = 0;
    curl_easy_getinfo(e, CURLINFO_CONNECT_TIME_T, &connect_us);
    curl_off_t received_bytes = 0;
    curl_easy_getinfo(e, CURLINFO_SIZE_DOWNLOAD_T, &received_bytes);
    fail(code, error, {connect_us > 0, received_bytes}, url_text_, transport_.timeout_s);
  }
  HttpResponse out;
  long status = 0;
  curl_easy_getinfo(e, CURLINFO_RESPONSE_CODE, &status);
  out.status = static_cast<int>(status);
  char* content_type = nullptr;
  if (curl_easy_getinfo(e, CURLINFO_CONTENT_TYPE, &content_type) == CURLE_OK && content_type != nullptr)
    out.content_type = content_type;
  out.body = std::move(received.body);
  return out;
}

void check_status(const HttpResponse& r) {
  if (r.status >= 200 && r.status < 300) return;
  nlohmann::json problem = nlohmann::json::parse(r.body, nullptr, false);
  if (problem.is_discarded() || !problem.is_object())
    problem = {{"status", r.status}, {"detail", r.body.empty() ? "HTTP " + std::to_string(r.status) : r.body}};
  throw ServerProblem(r.status, problem);
}

namespace {
nlohmann::json json_of(const HttpResponse& r) {
  check_status(r);
  if (r.body.empty()) return nlohmann::json::object();
  nlohmann::json doc = nlohmann::json::parse(r.body, nullptr, false);
  if (doc.is_discarded()) throw CliError(exit_other, "the server's answer is not JSON");
  return doc;
}
}  // namespace

nlohmann::json HttpClient::get_json(const std::string& target) const { return json_of(request("GET", target)); }

nlohmann::json HttpClient::post_json(const std::string& target, const nlohmann::json& body) const {
  return json_of(request("POST", target, body.dump()));
}

nlohmann::json HttpClient::delete_json(const std::string& target) const { return json_of(request("DELETE", target)); }

std::string HttpClient::get_text(const std::string& target, const std::string& accept) const {
  HttpResponse r = request("GET", target, "", accept);
  check_status(r);
  return std::move(r.body);
}

}  // namespace scree::client
