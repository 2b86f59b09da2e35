#include "store/experiment_store.hpp"

namespace scree::server {

namespace {
constexpr const char* kColumns = "id, name, lab, date, runout_m, document, created_at, owner_key, owner_name";

ExperimentRow read_row(const Statement& s) {
  return {s.int64("id"),        s.text("name"),
          s.text("lab"),        s.text("date"),
          s.real("runout_m"),   s.text("document"),
          s.text("created_at"), {s.opt_text("owner_key"), s.opt_text("owner_name")}};
}
}  // namespace

std::int64_t insert_experiment(Db& db, const ExperimentRow& row) {
  Statement s = db.prepare(
      "INSERT INTO experiments (name, lab, date, runout_m, document, created_at, owner_key, owner_name) "
      "VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8)");
  s.bind(1, row.name).bind(2, row.lab).bind(3, row.date).bind(4, row.runout_m).bind(5, row.document);
  s.bind(6, row.created_at).bind(7, row.owner.key_sha256).bind(8, row.owner.name);
  s.run();
  return db.last_insert_rowid();
}

std::optional<ExperimentRow> find_experiment(Db& db, std::int64_t id) {
  Statement s = db.prepare(std::string("SELECT ") + kColumns + " FROM experiments WHERE id = ?1");
  s.bind(1, id);
  if (!s.step()) return std::nullopt;
  return read_row(s);
}

std::vector<ExperimentRow> list_experiments(Db& db, const ExperimentFilter& f) {
  Statement s = db.prepare(std::string("SELECT ") + kColumns +
                           " FROM experiments WHERE (?1 IS NULL OR id < ?1) AND (?2 IS NULL OR lab = ?2) "
                           "AND (?4 IS NULL OR owner_name = ?4) ORDER BY id DESC LIMIT ?3");
  if (f.before_id) s.bind(1, *f.before_id);
  s.bind(2, f.lab).bind(3, f.limit).bind(4, f.owner);
  return s.rows(read_row);
}

void store_comparison(Db& db, std::int64_t job_id, std::int64_t experiment_id, const std::string& document,
                      const std::string& now) {
  Statement s = db.prepare(
      "INSERT OR REPLACE INTO comparisons (job_id, experiment_id, document, computed_at) VALUES (?1, ?2, ?3, ?4)");
  s.bind(1, job_id).bind(2, experiment_id).bind(3, document).bind(4, now);
  s.run();
}

}  // namespace scree::server
