// POST /v1/experiments, GET /v1/experiments, GET /v1/experiments/{id},
// GET /v1/jobs/{id}/compare/{experiment_id}.
#include "api/compare.hpp"
#include "api/experiment_validation.hpp"
#include "api/helpers.hpp"
#include "api/ownership.hpp"
#include "api/routes.hpp"
#include "http/problem.hpp"
#include "store/experiment_store.hpp"
#include "store/job_store.hpp"
#include "store/result_store.hpp"
#include "util/time.hpp"

namespace scree::server {

namespace {

nlohmann::json experiment_json(const ExperimentRow& row, bool full) {
  nlohmann::json doc = full ? nlohmann::json::parse(row.document) : nlohmann::json::object();
  if (!full) {
    doc["name"] = row.name;
    doc["lab"] = row.lab;
    doc["date"] = row.date;
    doc["runout_m"] = row.runout_m;
  }
  doc["id"] = row.id;
  doc["created_at"] = row.created_at;
  doc["owner"] = row.owner.name ? nlohmann::json(*row.owner.name) : nlohmann::json(nullptr);
  doc["links"] = {{"self", "/v1/experiments/" + std::to_string(row.id)}};
  return doc;
}

Response create(const Request& req, ApiContext& ctx) {
  auto body = json_body(req);
  if (auto* r = std::get_if<Response>(&body)) return std::move(*r);
  const auto& doc = std::get<nlohmann::json>(body);
  const FieldErrors errors = validate_experiment(doc);
  if (!errors.empty()) return validation_problem("the experiment document is invalid", errors);
  ExperimentRow row{0,
                    doc["name"].get<std::string>(),
                    doc["lab"].get<std::string>(),
                    doc["date"].get<std::string>(),
                    doc["runout_m"].get<double>(),
                    doc.dump(),
                    now_rfc3339(),
                    owner_of(req)};
  row.id = ctx.store.write([&](Db& db) { return insert_experiment(db, row); });
  Response r = json_response(201, experiment_json(row, true));
  r.with_header("Location", "/v1/experiments/" + std::to_string(row.id));
  return r;
}

Response get_one(const Request& req, ApiContext& ctx) {
  const auto id = parse_id(req.params.at("id"));
  const auto row = id ? ctx.store.read([&](Db& db) { return find_experiment(db, *id); }) : std::nullopt;
  if (!row) return problem(404, "Not Found", "no experiment " + req.params.at("id"));
  return json_response(200, experiment_json(*row, true));
}

Response list(const Request& req, ApiContext& ctx) {
  auto page = page_request(req, 50, 500);
  if (auto* r = std::get_if<Response>(&page)) return std::move(*r);
  const PageRequest& p = std::get<PageRequest>(page);
  ExperimentFilter f;
  f.before_id = p.before_id;
  f.limit = p.fetch;
  f.lab = req.query_value("lab");
  f.owner = req.query_value("owner");
  return query_answer(req, ctx, [&] {
    auto rows = ctx.store.read([&](Db& db) { return list_experiments(db, f); });
    return page_json(rows, f.limit, [](const ExperimentRow& r) { return experiment_json(r, false); });
  });
}

struct CompareInputs {
  std::optional<JobRow> job;
  std::optional<std::string> result;
  std::optional<ExperimentRow> experiment;
};

Response compare(const Request& req, ApiContext& ctx) {
  const auto job_id = parse_id(req.params.at("id"));
  const auto exp_id = parse_id(req.params.at("experiment_id"));
  if (!job_id) return problem(404, "Not Found", "no job " + req.params.at("id"));
  if (!exp_id) return problem(404, "Not Found", "no experiment " + req.params.at("experiment_id"));
  const CompareInputs in = ctx.store.read([&](Db& db) {
    return CompareInputs{find_job(db, *job_id), find_result(db, *job_id), find_experiment(db, *exp_id)};
  });
  if (!in.job) return problem(404, "Not Found", "no job " + std::to_string(*job_id));
  if (!in.experiment) return problem(404, "Not Found", "no experiment " + std::to_string(*exp_id));
  if (!in.result)
    return problem(409, "Conflict",
                   "job " + std::to_string(*job_id) + " is " + in.job->status + "; it has no result yet");
  nlohmann::json doc =
      compare_result(nlohmann::json::parse(*in.result), nlohmann::json::parse(in.experiment->document));
  doc["job_id"] = *job_id;
  doc["experiment_id"] = *exp_id;
  const std::string now = now_rfc3339();
  doc["computed_at"] = now;
  try {
    ctx.store.write([&](Db& db) { store_comparison(db, *job_id, *exp_id, doc.dump(), now); });
  } catch (const DbError& e) {
    ctx.log.info(std::string("comparison not cached: ") + e.what());  // the answer stands without the cache
  }
  return json_response(200, doc);
}

}  // namespace

void add_experiment_routes(Router& router, ApiContext& ctx) {
  router.add("POST", "/v1/experiments", Access::submit, [&ctx](const Request& r) { return create(r, ctx); });
  router.add("GET", "/v1/experiments", Access::read, [&ctx](const Request& r) { return list(r, ctx); });
  router.add("GET", "/v1/experiments/{id}", Access::read, [&ctx](const Request& r) { return get_one(r, ctx); });
  router.add("GET", "/v1/jobs/{id}/compare/{experiment_id}", Access::read,
             [&ctx](const Request& r) { return compare(r, ctx); });
}

}  // namespace scree::server
