#include "api_fixture.hpp"

namespace scree::server::test {

InProcessApi::InProcessApi(ApiKeys keys) : dir_("scree-api"), keys_(std::move(keys)) {
  store_ = std::make_unique<Store>((dir_.path() / "api.db").string());
  pool_ = std::make_unique<WorkerPool>(*store_, executor_, metrics_, log_, WorkerPoolOptions{0, 1, 1, 1.0, 1.0, {}});
  ctx_ = std::make_unique<ApiContext>(
      ApiContext{*store_, *pool_, metrics_, log_, keys_, false, "{}", "{}", "test", nullptr, {}, nullptr});
  router_ = std::make_unique<Router>(make_router(*ctx_));
}

Response InProcessApi::call(const std::string& method, const std::string& path, const std::string& body,
                            std::map<std::string, std::string> headers, std::multimap<std::string, std::string> query) {
  Request r;
  r.method = method;
  r.path = path;
  r.body = body;
  r.headers = std::move(headers);
  r.query = std::move(query);
  return dispatch(*router_, *ctx_, r);
}

}  // namespace scree::server::test
