// POST /v1/calibrations, GET /v1/calibrations, GET /v1/calibrations/{id}, its report (JSON,
// Markdown and the Markdown's SVG figures), its jobs, POST /v1/calibrations/{id}:cancel and
// DELETE /v1/calibrations/{id}.
#include "api/admission.hpp"
#include "api/calibration_json.hpp"
#include "api/helpers.hpp"
#include "api/job_json.hpp"
#include "api/ownership.hpp"
#include "api/routes.hpp"
#include "calibrations/calibration_request.hpp"
#include "calibrations/calibration_runner.hpp"
#include "http/problem.hpp"
#include "spec/job_spec_json.hpp"
#include "store/calibration_store.hpp"
#include "store/experiment_store.hpp"
#include "store/job_store.hpp"
#include "util/sha256.hpp"
#include "util/time.hpp"

namespace scree::server {

namespace {

Response not_found(const std::string& id) { return problem(404, "Not Found", "no calibration " + id); }

Response submit(const Request& req, ApiContext& ctx) {
  auto body = json_body(req);
  if (auto* r = std::get_if<Response>(&body)) return std::move(*r);
  const auto key = req.header("idempotency-key");
  if (key && (key->empty() || key->size() > 200))
    return problem(400, "Bad Request", "Idempotency-Key must be 1 to 200 characters");
  const ExperimentLookup lookup = [&ctx](std::int64_t id) -> std::optional<nlohmann::json> {
    const auto row = ctx.store.read([&](Db& db) { return find_experiment(db, id); });
    if (!row) return std::nullopt;
    return nlohmann::json::parse(row->document);
  };
  const CalibrationRequestParse parsed = parse_calibration_request(std::get<nlohmann::json>(body), lookup);
  if (!parsed.normalised) return validation_problem("the calibration request is invalid", parsed.errors);
  // Its simulations are jobs of the base spec's size (with changed parameters): each must be
  // within the per-job limits.
  if (const ParseResult base = parse_job_spec(parsed.normalised->at("base")); base.spec)
    if (auto refused =
            refuse_over_job_limits(estimate_job_cost(*base.spec, ctx.admission.model), ctx.admission, "/base"))
      return std::move(*refused);
  NewCalibration c;
  c.name = parsed.normalised->at("name").get<std::string>();
  c.experiment_id = parsed.normalised->at("experiment_id").get<std::int64_t>();
  c.request = parsed.normalised->dump();
  c.request_sha256 = sha256_hex(c.request);
  c.idempotency_key = key;
  c.owner = owner_of(req);
  // Read in the insert's transaction: the 202 shows the calibration as stored (queued).
  std::optional<CalibrationRow> row;
  const InsertOutcome outcome = ctx.store.write([&](Db& db) {
    const InsertOutcome o = insert_calibration(db, c, now_rfc3339());
    if (o.status == InsertStatus::created || o.status == InsertStatus::replayed) row = find_calibration(db, o.id);
    return o;
  });
  if (outcome.status == InsertStatus::other_owner) return foreign_idempotency_key();
  if (outcome.status == InsertStatus::key_conflict)
    return validation_problem("this Idempotency-Key was used for another calibration request (calibration " +
                                  std::to_string(outcome.id) + ")",
                              {{"", "body differs from the first request with this Idempotency-Key"}});
  if (outcome.status == InsertStatus::created && ctx.calibrations) ctx.calibrations->notify();
  Response r = json_response(202, calibration_json(*row, true));
  r.with_header("Location", "/v1/calibrations/" + std::to_string(outcome.id))
      .with_header("ETag", calibration_etag(*row));
  if (outcome.status == InsertStatus::replayed) r.with_header("Idempotent-Replayed", "true");
  return r;
}

Response get_one(const Request& req, ApiContext& ctx) {
  const auto id = parse_id(req.params.at("id"));
  const auto row = id ? ctx.store.read([&](Db& db) { return find_calibration(db, *id); }) : std::nullopt;
  if (!row) return not_found(req.params.at("id"));
  const std::string etag = calibration_etag(*row);
  if (req.if_none_match(etag)) return not_modified(etag);
  Response r = json_response(200, calibration_json(*row, true));
  r.with_header("ETag", etag).with_header("Cache-Control", "no-cache");
  return r;
}

Response list(const Request& req, ApiContext& ctx) {
  auto page = page_request(req, 50, 500);
  if (auto* r = std::get_if<Response>(&page)) return std::move(*r);
  CalibrationFilter f;
  f.limit = std::get<PageRequest>(page).fetch;
  f.before_id = std::get<PageRequest>(page).before_id;
  f.status = req.query_value("status");
  f.owner = req.query_value("owner");
  if (f.status && !is_work_status(*f.status))
    return problem(400, "Bad Request", "status must be queued, running, succeeded, failed or cancelled");
  if (const auto e = req.query_value("experiment_id")) {
    f.experiment_id = parse_id(*e);
    if (!f.experiment_id) return problem(400, "Bad Request", "experiment_id must be a positive integer");
  }
  return query_answer(req, ctx, [&] {
    auto rows = ctx.store.read([&](Db& db) { return list_calibrations(db, f); });
    return page_json(rows, f.limit, [](const CalibrationRow& c) { return calibration_json(c, false); });
  });
}

// The stored report texts, or the 404 / 409 problem.
std::variant<CalibrationReportTexts, Response> report_texts(const Request& req, ApiContext& ctx) {
  const auto id = parse_id(req.params.at("id"));
  const auto texts = id ? ctx.store.read([&](Db& db) { return find_calibration_report(db, *id); }) : std::nullopt;
  if (!texts) return not_found(req.params.at("id"));
  if (!texts->report)
    return problem(409, "Conflict",
                   "calibration " + std::to_string(*id) + " is " + texts->status + "; it has no report");
  return *texts;
}

Response report(const Request& req, ApiContext& ctx) {
  auto texts = report_texts(req, ctx);
  if (auto* r = std::get_if<Response>(&texts)) return std::move(*r);
  Response r;
  r.body = *std::get<CalibrationReportTexts>(texts).report;
  return r;
}

Response report_markdown(const Request& req, ApiContext& ctx) {
  auto texts = report_texts(req, ctx);
  if (auto* r = std::get_if<Response>(&texts)) return std::move(*r);
  Response r;
  r.content_type = "text/markdown; charset=utf-8";
  r.body = std::get<CalibrationReportTexts>(texts).report_markdown.value_or("");
  return r;
}

Response report_figure(const Request& req, ApiContext& ctx, const std::string& file) {
  auto texts = report_texts(req, ctx);
  if (auto* r = std::get_if<Response>(&texts)) return std::move(*r);
  const auto files =
      nlohmann::json::parse(std::get<CalibrationReportTexts>(texts).report_files.value_or("{}"), nullptr, false);
  if (!files.is_object() || !files.contains(file) || !files[file].is_string())
    return problem(404, "Not Found", "the report has no figure " + file);
  Response r;
  r.content_type = "image/svg+xml";
  r.body = files[file].get<std::string>();
  return r;
}

Response jobs(const Request& req, ApiContext& ctx) {
  const auto id = parse_id(req.params.at("id"));
  if (!id) return not_found(req.params.at("id"));
  struct Found {
    bool exists = false;
    std::vector<JobRow> jobs;
  };
  const Found found = ctx.store.read([&](Db& db) {
    Found f;
    f.exists = find_calibration(db, *id).has_value();
    for (std::int64_t j : calibration_job_ids(db, *id))
      if (auto row = find_job(db, j)) f.jobs.push_back(std::move(*row));
    return f;
  });
  if (!found.exists) return not_found(std::to_string(*id));
  nlohmann::json items = nlohmann::json::array();
  for (const JobRow& j : found.jobs) items.push_back(job_json(j, false));
  return json_response(200, {{"items", items}});
}

// As for jobs: marks the calibration (and its jobs no other calibration waits for) and returns at
// once, 200 when it was queued, 202 when it runs (its runner stops within its poll period).
Response cancel(const Request& req, ApiContext& ctx) {
  const auto id = parse_id(req.params.at("id"));
  if (!id) return not_found(req.params.at("id"));
  std::optional<CalibrationRow> row;
  std::optional<Response> forbidden;
  const CalibrationCancelResult res = ctx.store.write([&](Db& db) {
    const auto owner = find_owner(db, kCalibrations.table, *id);
    if (!owner) return CalibrationCancelResult{};
    if ((forbidden = forbid_foreign(req, *owner, "calibration " + std::to_string(*id))))
      return CalibrationCancelResult{};
    CalibrationCancelResult r = request_calibration_cancel(db, *id, now_rfc3339());
    for (std::int64_t job : r.jobs_to_cancel) request_cancel(db, kJobs, job, now_rfc3339());
    row = find_calibration(db, *id);
    return r;
  });
  if (forbidden) return std::move(*forbidden);
  switch (res.outcome) {
    case CancelOutcome::not_found:
      return not_found(std::to_string(*id));
    case CancelOutcome::already_final:
      return problem(409, "Conflict", "calibration " + std::to_string(*id) + " is already " + res.status);
    case CancelOutcome::cancelled:
    case CancelOutcome::cancel_requested:
      break;
  }
  for (std::int64_t job : res.jobs_to_cancel) ctx.pool.cancel(job);
  if (ctx.calibrations) ctx.calibrations->notify();
  Response r = json_response(res.outcome == CancelOutcome::cancelled ? 200 : 202, calibration_json(*row, false));
  r.with_header("ETag", calibration_etag(*row));
  return r;
}

}  // namespace

void add_calibration_routes(Router& router, ApiContext& ctx) {
  router.add("POST", "/v1/calibrations", Access::submit, [&ctx](const Request& r) { return submit(r, ctx); });
  router.add("GET", "/v1/calibrations", Access::read, [&ctx](const Request& r) { return list(r, ctx); });
  router.add("GET", "/v1/calibrations/{id}", Access::read, [&ctx](const Request& r) { return get_one(r, ctx); });
  router.add("DELETE", "/v1/calibrations/{id}", Access::submit, [&ctx](const Request& r) { return cancel(r, ctx); });
  router.add("POST", "/v1/calibrations/{id}:cancel", Access::submit,
             [&ctx](const Request& r) { return cancel(r, ctx); });
  router.add("GET", "/v1/calibrations/{id}/report", Access::read, [&ctx](const Request& r) { return report(r, ctx); });
  router.add("GET", "/v1/calibrations/{id}/report.md", Access::read,
             [&ctx](const Request& r) { return report_markdown(r, ctx); });
  for (const char* file : {"report-curves.svg", "report-residual.svg"})
    router.add("GET", std::string("/v1/calibrations/{id}/") + file, Access::read,
               [&ctx, file](const Request& r) { return report_figure(r, ctx, file); });
  router.add("GET", "/v1/calibrations/{id}/jobs", Access::read, [&ctx](const Request& r) { return jobs(r, ctx); });
}

}  // namespace scree::server
