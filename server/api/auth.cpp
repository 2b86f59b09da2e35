#include "api/auth.hpp"

#include <sstream>

#include "http/problem.hpp"
#include "util/sha256.hpp"

namespace scree::server {

namespace {
bool is_hex64(const std::string& s) {
  if (s.size() != 64) return false;
  for (char c : s)
    if (!((c >= '0' && c <= '9') || (c >= 'a' && c <= 'f'))) return false;
  return true;
}
}  // namespace

ApiKeys ApiKeys::parse(const std::string& text, FieldErrors& errors) {
  ApiKeys out;
  std::istringstream in(text);
  int number = 0;
  for (std::string line; std::getline(in, line);) {
    ++number;
    if (const auto hash = line.find('#'); hash != std::string::npos) line.erase(hash);
    std::istringstream fields(line);
    std::string digest, role, name;
    if (!(fields >> digest)) continue;
    const std::string where = "/line/" + std::to_string(number);
    fields >> role;
    std::getline(fields, name);
    if (const auto start = name.find_first_not_of(" \t"); start != std::string::npos) name.erase(0, start);
    for (char& c : digest) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    if (!is_hex64(digest)) {
      errors.push_back({where, "must start with the key's SHA-256 as 64 hex digits"});
      continue;
    }
    ApiKey key{digest, Role::read, name.empty() ? "key" + std::to_string(number) : name};
    if (role == "read")
      key.role = Role::read;
    else if (role == "submit")
      key.role = Role::submit;
    else if (role == "admin")
      key.role = Role::admin;
    else {
      errors.push_back({where, "role must be read, submit or admin (got '" + role + "')"});
      continue;
    }
    out.keys_.push_back(std::move(key));
  }
  return out;
}

const ApiKey* ApiKeys::find(const std::string& secret) const {
  const std::string digest = sha256_hex(secret);
  for (const ApiKey& k : keys_)
    if (k.sha256_hex == digest) return &k;
  return nullptr;
}

std::optional<std::string> presented_key(const Request& request) {
  if (auto auth = request.header("authorization")) {
    const std::string prefix = "Bearer ";
    if (auth->size() > prefix.size() && auth->compare(0, prefix.size(), prefix) == 0)
      return auth->substr(prefix.size());
  }
  if (auto key = request.header("x-api-key")) return *key;
  return std::nullopt;
}

std::optional<Response> check_access(Request& request, Access access, const ApiKeys& keys, bool private_reads) {
  if (keys.empty() || access == Access::open) return std::nullopt;
  const auto secret = presented_key(request);
  if (access == Access::read && !private_reads) {
    if (const ApiKey* key = secret ? keys.find(*secret) : nullptr)
      request.caller = Caller{key->sha256_hex, key->name, key->role == Role::admin};
    return std::nullopt;
  }
  if (!secret) {
    Response r = problem(401, "Unauthorized", "this request needs an API key (Authorization: Bearer KEY or X-API-Key)");
    r.with_header("WWW-Authenticate", "Bearer");
    return r;
  }
  const ApiKey* key = keys.find(*secret);
  if (!key) {
    Response r = problem(401, "Unauthorized", "unknown API key");
    r.with_header("WWW-Authenticate", "Bearer error=\"invalid_token\"");
    return r;
  }
  const Role needed = access == Access::admin ? Role::admin : access == Access::submit ? Role::submit : Role::read;
  if (static_cast<int>(key->role) < static_cast<int>(needed))
    return problem(403, "Forbidden", "the key '" + key->name + "' may not do this");
  request.caller = Caller{key->sha256_hex, key->name, key->role == Role::admin};
  return std::nullopt;
}

}  // namespace scree::server
