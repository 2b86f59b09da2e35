#include "store/result_store.hpp"

namespace scree::server {

namespace {
std::optional<double> number_or_null(const nlohmann::json& doc, const nlohmann::json::json_pointer& p) {
  if (!doc.contains(p)) return std::nullopt;
  const auto& v = doc.at(p);
  if (!v.is_number()) return std::nullopt;
  return v.get<double>();
}
}  // namespace

void store_result(Db& db, std::int64_t job_id, const nlohmann::json& result, const std::string& now) {
  using P = nlohmann::json::json_pointer;
  Statement s = db.prepare(
      "INSERT OR REPLACE INTO results (job_id, document, front_x_m, x95_m, x99_m, particles_moving, wall_s, "
      "created_at) "
      "VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8)");
  s.bind(1, job_id).bind(2, result.dump()).bind(3, number_or_null(result, P("/runout/front_x_m")));
  s.bind(4, number_or_null(result, P("/runout/x95_m"))).bind(5, number_or_null(result, P("/runout/x99_m")));
  const auto moving = number_or_null(result, P("/stats/particles_moving"));
  if (moving)
    s.bind(6, static_cast<std::int64_t>(*moving));
  else
    s.bind_null(6);
  s.bind(7, number_or_null(result, P("/stats/wall_s"))).bind(8, now);
  s.run();

  Statement del = db.prepare("DELETE FROM series WHERE job_id = ?1");
  del.bind(1, job_id);
  del.run();
  const auto series = result.find("series");
  if (series == result.end() || !series->is_object() || !series->contains("t_s")) return;
  const auto& t = (*series)["t_s"];
  auto at = [&](const char* key, std::size_t i) -> std::optional<double> {
    const auto it = series->find(key);
    if (it == series->end() || !it->is_array() || i >= it->size() || !(*it)[i].is_number()) return std::nullopt;
    return (*it)[i].get<double>();
  };
  Statement ins = db.prepare(
      "INSERT INTO series (job_id, step, t_s, kinetic_energy_mean_j, coordination_number, front_x_m, "
      "segregation_alpha_mean) VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7)");
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (!t[i].is_number()) continue;
    ins.reset();
    ins.bind(1, job_id).bind(2, static_cast<std::int64_t>(i)).bind(3, t[i].get<double>());
    ins.bind(4, at("kinetic_energy_mean_j", i)).bind(5, at("coordination_number", i)).bind(6, at("front_x_m", i));
    ins.bind(7, at("segregation_alpha_mean", i));
    ins.run();
  }
}

std::optional<std::string> find_result(Db& db, std::int64_t job_id) {
  Statement s = db.prepare("SELECT document FROM results WHERE job_id = ?1");
  s.bind(1, job_id);
  if (!s.step()) return std::nullopt;
  return s.text("document");
}

bool is_runout_sort_column(const std::string& c) {
  return c == "job_id" || c == "front_x_m" || c == "x95_m" || c == "x99_m";
}

std::vector<RunoutRow> query_runout(Db& db, const RunoutFilter& f) {
  // The sort column comes from the whitelist above, never from the request text itself.
  const std::string column = is_runout_sort_column(f.sort_column) ? f.sort_column : "job_id";
  // Ties broken by job_id in the same direction, so an index on the column (which holds the
  // rowid, i.e. job_id) gives the whole order without sorting. NULLs sort first ascending.
  const char* direction = f.descending ? " DESC" : " ASC";
  const std::string order = std::string(" ORDER BY r.") + column + direction + ", r.job_id" + direction;
  // The page is chosen first (results drive the loop, CROSS JOIN keeps that order, so a sort
  // column index is walked and the scan stops at the page end); tags and species fractions are
  // then looked up for the page's rows only.
  const std::string page_order = std::string(" ORDER BY p.") + column + direction + ", p.job_id" + direction;
  Statement s = db.prepare(
      "SELECT p.job_id, p.name, p.front_x_m, p.x95_m, p.x99_m, p.finished_at, "
      "(SELECT json_group_array(tag) FROM job_tags WHERE job_id = p.job_id) AS tags, "
      "(SELECT json_group_object(species, mass_fraction) FROM job_species WHERE job_id = p.job_id) AS fractions "
      "FROM (SELECT r.job_id, j.name, r.front_x_m, r.x95_m, r.x99_m, j.finished_at "
      "FROM results r CROSS JOIN jobs j ON j.id = r.job_id WHERE j.status = 'succeeded' "
      "AND (?1 IS NULL OR j.name = ?1) "
      "AND (?2 IS NULL OR EXISTS (SELECT 1 FROM job_tags t WHERE t.job_id = j.id AND t.tag = ?2)) "
      "AND (?3 IS NULL OR EXISTS (SELECT 1 FROM job_species s WHERE s.job_id = j.id AND s.species = ?3 "
      "AND (?4 IS NULL OR s.mass_fraction >= ?4) AND (?5 IS NULL OR s.mass_fraction <= ?5)))" +
      order + " LIMIT ?6 OFFSET ?7) p" + page_order);
  s.bind(1, f.name).bind(2, f.tag).bind(3, f.species).bind(4, f.min_fraction).bind(5, f.max_fraction);
  s.bind(6, f.limit).bind(7, f.offset);
  std::vector<RunoutRow> out;
  while (s.step()) {
    RunoutRow r;
    r.job_id = s.int64("job_id");
    r.name = s.text("name");
    r.front_x_m = s.opt_real("front_x_m");
    r.x95_m = s.opt_real("x95_m");
    r.x99_m = s.opt_real("x99_m");
    r.finished_at = s.text("finished_at");
    const auto tags = nlohmann::json::parse(s.text("tags"), nullptr, false);
    if (tags.is_array())
      for (const auto& t : tags) r.tags.push_back(t.get<std::string>());
    const auto fr = nlohmann::json::parse(s.text("fractions"), nullptr, false);
    if (fr.is_object())
      for (const auto& [k, v] : fr.items()) r.species_fraction[k] = v.get<double>();
    out.push_back(std::move(r));
  }
  return out;
}

}  // namespace scree::server
