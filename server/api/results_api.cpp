// GET /v1/jobs/{id}/result and its sub-resources /deposit, /series, /stations (JSON or CSV).
#include "api/csv.hpp"
#include "api/helpers.hpp"
#include "api/routes.hpp"
#include "http/problem.hpp"
#include "store/job_store.hpp"
#include "store/result_store.hpp"

namespace scree::server {

namespace {

struct Loaded {
  std::optional<JobRow> job;
  std::optional<std::string> result;
};

// The result text, or the 404/409 problem.
std::variant<std::string, Response> load_result(const Request& req, ApiContext& ctx) {
  const auto id = parse_id(req.params.at("id"));
  if (!id) return problem(404, "Not Found", "no job " + req.params.at("id"));
  const Loaded l = ctx.store.read([&](Db& db) { return Loaded{find_job(db, *id), find_result(db, *id)}; });
  if (!l.job) return problem(404, "Not Found", "no job " + std::to_string(*id));
  if (!l.result)
    return problem(409, "Conflict",
                   "job " + std::to_string(*id) + " is " + l.job->status + "; a result exists once it has succeeded");
  return *l.result;
}

Response csv_response(std::string body) {
  Response r;
  r.content_type = "text/csv; charset=utf-8";
  r.body = std::move(body);
  return r;
}

Response full(const Request& req, ApiContext& ctx) {
  auto loaded = load_result(req, ctx);
  if (auto* r = std::get_if<Response>(&loaded)) return std::move(*r);
  if (wants_csv(req) && req.header("accept").value_or("").find("json") == std::string::npos)
    return problem(406, "Not Acceptable", "the full result is JSON only; /deposit, /series and /stations are also CSV");
  const std::string etag = "\"result-" + req.params.at("id") + "\"";
  if (req.if_none_match(etag)) return not_modified(etag);
  Response r;
  r.body = std::move(std::get<std::string>(loaded));
  r.with_header("ETag", etag);
  return r;
}

template <class ToCsv>
Response part(const Request& req, ApiContext& ctx, const char* key, ToCsv to_csv) {
  auto loaded = load_result(req, ctx);
  if (auto* r = std::get_if<Response>(&loaded)) return std::move(*r);
  const auto doc = nlohmann::json::parse(std::get<std::string>(loaded));
  const nlohmann::json section = doc.value(key, nlohmann::json());
  if (wants_csv(req)) return csv_response(to_csv(section));
  return json_response(200, section);
}

}  // namespace

void add_result_routes(Router& router, ApiContext& ctx) {
  router.add("GET", "/v1/jobs/{id}/result", Access::read, [&ctx](const Request& r) { return full(r, ctx); });
  router.add("GET", "/v1/jobs/{id}/result/deposit", Access::read,
             [&ctx](const Request& r) { return part(r, ctx, "deposit", deposit_csv); });
  router.add("GET", "/v1/jobs/{id}/result/series", Access::read,
             [&ctx](const Request& r) { return part(r, ctx, "series", series_csv); });
  router.add("GET", "/v1/jobs/{id}/result/stations", Access::read,
             [&ctx](const Request& r) { return part(r, ctx, "stations", stations_csv); });
}

}  // namespace scree::server
