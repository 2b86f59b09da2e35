#include "api/read_cache.hpp"

#include <mutex>

#include "api/context.hpp"
#include "api/helpers.hpp"
#include "http/problem.hpp"
#include "util/sha256.hpp"

namespace scree::server {

std::string read_cache_key(const Request& request) {
  // Lengths before the texts: no choice of bytes in a parameter can imitate another query.
  std::string key = std::to_string(request.path.size()) + ":" + request.path;
  for (const auto& [name, value] : request.query)
    key += "&" + std::to_string(name.size()) + ":" + name + "=" + std::to_string(value.size()) + ":" + value;
  return key;
}

std::shared_ptr<const ReadCache::Entry> ReadCache::find(const std::string& key, std::uint64_t generation) const {
  std::shared_lock lock(mutex_);
  const auto it = entries_.find(key);
  if (it == entries_.end() || it->second->generation != generation) return nullptr;
  return it->second;
}

void ReadCache::put(const std::string& key, std::shared_ptr<const Entry> entry) {
  std::unique_lock lock(mutex_);
  if (entries_.size() >= max_entries_ && !entries_.count(key)) {
    // Full: what no longer matches the newest generation goes first, else everything.
    std::erase_if(entries_, [&](const auto& e) { return e.second->generation != entry->generation; });
    if (entries_.size() >= max_entries_) entries_.clear();
  }
  entries_[key] = std::move(entry);
}

Response ReadCache::answer(const Request& request, Store& store, const std::function<nlohmann::json()>& compute) {
  const std::string key = read_cache_key(request);
  const std::uint64_t generation = store.generation();  // before the read: see store.hpp
  std::shared_ptr<const Entry> entry = find(key, generation);
  if (!entry) {
    auto fresh = std::make_shared<Entry>();
    fresh->generation = generation;
    fresh->body = dump_json(compute());
    fresh->etag = "\"" + sha256_hex(fresh->body).substr(0, 32) + "\"";
    entry = fresh;
    put(key, std::move(fresh));
  }
  if (request.if_none_match(entry->etag)) return not_modified(entry->etag);
  Response r;
  r.body = entry->body;
  r.with_header("ETag", entry->etag).with_header("Cache-Control", "no-cache");
  return r;
}

Response query_answer(const Request& request, ApiContext& ctx, const std::function<nlohmann::json()>& compute) {
  if (ctx.read_cache) return ctx.read_cache->answer(request, ctx.store, compute);
  return json_response(200, compute());
}

}  // namespace scree::server
