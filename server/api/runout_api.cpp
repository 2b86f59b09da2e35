// GET /v1/runout: runout figures of succeeded jobs, for hazard front-ends.
//   ?name= &tag= &species=NAME &min_fraction= &max_fraction= (the species' share of the job's
//   grain mass, 0..1) &sort=[-]job_id|front_x_m|x95_m|x99_m &limit= &cursor=
#include "api/helpers.hpp"
#include "api/routes.hpp"
#include "http/problem.hpp"
#include "store/result_store.hpp"

namespace scree::server {

namespace {

nlohmann::json opt(const std::optional<double>& v) { return v ? nlohmann::json(*v) : nlohmann::json(nullptr); }

nlohmann::json runout_page(std::vector<RunoutRow> rows, const RunoutFilter& f) {
  nlohmann::json next = nullptr;
  if (static_cast<int>(rows.size()) == f.limit) {
    rows.pop_back();
    next = std::to_string(f.offset + static_cast<std::int64_t>(rows.size()));
  }
  nlohmann::json items = nlohmann::json::array();
  for (const RunoutRow& r : rows)
    items.push_back({{"job_id", r.job_id},
                     {"name", r.name},
                     {"tags", r.tags},
                     {"species_mass_fraction", r.species_fraction},
                     {"front_x_m", opt(r.front_x_m)},
                     {"x95_m", opt(r.x95_m)},
                     {"x99_m", opt(r.x99_m)},
                     {"finished_at", r.finished_at}});
  return {{"items", items}, {"next_cursor", next}};
}

// Through the read cache: polled by front-ends, it answers from memory (or 304) between writes.
Response runout(const Request& req, ApiContext& ctx) {
  RunoutFilter f;
  auto limit = limit_param(req, 100, 1000);
  if (auto* r = std::get_if<Response>(&limit)) return std::move(*r);
  f.limit = std::get<int>(limit) + 1;  // one more tells whether another page exists
  f.name = req.query_value("name");
  f.tag = req.query_value("tag");
  f.species = req.query_value("species");
  auto min_fraction = number_param(req, "min_fraction");
  if (auto* r = std::get_if<Response>(&min_fraction)) return std::move(*r);
  auto max_fraction = number_param(req, "max_fraction");
  if (auto* r = std::get_if<Response>(&max_fraction)) return std::move(*r);
  f.min_fraction = std::get<std::optional<double>>(min_fraction);
  f.max_fraction = std::get<std::optional<double>>(max_fraction);
  if ((f.min_fraction || f.max_fraction) && !f.species)
    return problem(400, "Bad Request", "min_fraction and max_fraction need species=NAME");
  for (const auto& v : {f.min_fraction, f.max_fraction})
    if (v && (*v < 0.0 || *v > 1.0))
      return problem(400, "Bad Request", "min_fraction and max_fraction are mass fractions from 0 to 1");
  std::string sort = req.query_value("sort").value_or("-job_id");
  f.descending = !sort.empty() && sort.front() == '-';
  if (f.descending) sort.erase(0, 1);
  if (!is_runout_sort_column(sort))
    return problem(400, "Bad Request", "sort must be job_id, front_x_m, x95_m or x99_m, optionally with a leading '-'");
  f.sort_column = sort;
  if (const auto cursor = req.query_value("cursor")) {
    const auto offset = parse_id(*cursor);
    if (!offset) return problem(400, "Bad Request", "cursor is not one this server gave out");
    f.offset = *offset;
  }
  return query_answer(req, ctx,
                      [&] { return runout_page(ctx.store.read([&](Db& db) { return query_runout(db, f); }), f); });
}

}  // namespace

void add_runout_routes(Router& router, ApiContext& ctx) {
  router.add("GET", "/v1/runout", Access::read, [&ctx](const Request& r) { return runout(r, ctx); });
}

}  // namespace scree::server
