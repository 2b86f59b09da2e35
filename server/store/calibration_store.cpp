#include "store/calibration_store.hpp"

namespace scree::server {

namespace {

std::string calibration_columns() {
  return std::string(kWorkRowColumns) +
         ", experiment_id, stage, simulations_done, simulations_total, jobs_submitted, cache_hits, verdict";
}

CalibrationRow read_row(const Statement& s) {
  CalibrationRow c;
  read_work_row(s, c);
  c.experiment_id = s.int64("experiment_id");
  c.progress.stage = s.opt_text("stage");
  c.progress.simulations_done = s.int64("simulations_done");
  c.progress.simulations_total = s.int64("simulations_total");
  c.progress.jobs_submitted = s.int64("jobs_submitted");
  c.progress.cache_hits = s.int64("cache_hits");
  c.verdict = s.opt_text("verdict");
  return c;
}

}  // namespace

InsertOutcome insert_calibration(Db& db, const NewCalibration& c, const std::string& now) {
  if (const auto earlier = find_idempotent(db, kCalibrations, c.idempotency_key, c.request_sha256, c.owner))
    return *earlier;
  Statement ins = db.prepare(
      "INSERT INTO calibrations (name, status, experiment_id, request, request_sha256, idempotency_key, created_at, "
      "updated_at, owner_key, owner_name) VALUES (?1, 'queued', ?2, ?3, ?4, ?5, ?6, ?6, ?7, ?8)");
  ins.bind(1, c.name).bind(2, c.experiment_id).bind(3, c.request).bind(4, c.request_sha256);
  ins.bind(5, c.idempotency_key).bind(6, now).bind(7, c.owner.key_sha256).bind(8, c.owner.name);
  ins.run();
  return {InsertStatus::created, db.last_insert_rowid()};
}

std::optional<CalibrationRow> find_calibration(Db& db, std::int64_t id) {
  Statement s = db.prepare("SELECT " + calibration_columns() + ", request FROM calibrations WHERE id = ?1");
  s.bind(1, id);
  if (!s.step()) return std::nullopt;
  CalibrationRow c = read_row(s);
  c.request = s.text("request");
  return c;
}

std::vector<CalibrationRow> list_calibrations(Db& db, const CalibrationFilter& f) {
  Statement s =
      db.prepare("SELECT " + calibration_columns() +
                 " FROM calibrations WHERE (?1 IS NULL OR status = ?1) AND (?2 IS NULL OR experiment_id = ?2)"
                 " AND (?3 IS NULL OR id < ?3) AND (?5 IS NULL OR owner_name = ?5) ORDER BY id DESC LIMIT ?4");
  s.bind(1, f.status);
  if (f.experiment_id) s.bind(2, *f.experiment_id);
  if (f.before_id) s.bind(3, *f.before_id);
  s.bind(4, f.limit).bind(5, f.owner);
  return s.rows(read_row);
}

std::optional<ClaimedCalibration> claim_next_calibration(Db& db, const std::string& now) {
  const auto id = claim_next(db, kCalibrations, now);
  if (!id) return std::nullopt;
  Statement s = db.prepare("SELECT request, owner_key, owner_name FROM calibrations WHERE id = ?1");
  s.bind(1, *id);
  s.step();
  return ClaimedCalibration{*id, s.text("request"), Owner{s.opt_text("owner_key"), s.opt_text("owner_name")}};
}

void update_calibration_progress(Db& db, std::int64_t id, const CalibrationProgress& p, const std::string& now) {
  Statement s = db.prepare(
      "UPDATE calibrations SET stage = ?2, simulations_done = ?3, simulations_total = ?4, jobs_submitted = ?5, "
      "cache_hits = ?6, updated_at = ?7, revision = revision + 1 WHERE id = ?1 AND status = 'running'");
  s.bind(1, id).bind(2, p.stage).bind(3, p.simulations_done).bind(4, p.simulations_total);
  s.bind(5, p.jobs_submitted).bind(6, p.cache_hits).bind(7, now);
  s.run();
}

void link_calibration_job(Db& db, std::int64_t calibration_id, std::int64_t job_id) {
  Statement s = db.prepare("INSERT OR IGNORE INTO calibration_jobs (calibration_id, job_id) VALUES (?1, ?2)");
  s.bind(1, calibration_id).bind(2, job_id);
  s.run();
}

std::vector<std::int64_t> calibration_job_ids(Db& db, std::int64_t calibration_id) {
  Statement s = db.prepare("SELECT job_id FROM calibration_jobs WHERE calibration_id = ?1 ORDER BY job_id");
  s.bind(1, calibration_id);
  std::vector<std::int64_t> out;
  while (s.step()) out.push_back(s.int64("job_id"));
  return out;
}

bool calibration_cancel_requested(Db& db, std::int64_t id) {
  Statement s = db.prepare("SELECT cancel_requested FROM calibrations WHERE id = ?1");
  s.bind(1, id);
  return s.step() && s.int64("cancel_requested") != 0;
}

void complete_calibration(Db& db, std::int64_t id, const CalibrationOutcome& o, const std::string& now) {
  complete_running(db, kCalibrations, id, o.status, o.error, now,
                   "started_at = CASE WHEN ?2 = 'queued' AND cancel_requested = 0 THEN NULL ELSE started_at END, "
                   "stage = CASE WHEN ?2 = 'succeeded' AND cancel_requested = 0 THEN 'done' ELSE stage END, "
                   "verdict = ?5, report = ?6, report_markdown = ?7, report_files = ?8",
                   [&o](Statement& s) {
                     s.bind(5, o.verdict).bind(6, o.report).bind(7, o.report_markdown).bind(8, o.report_files);
                   });
}

std::optional<CalibrationReportTexts> find_calibration_report(Db& db, std::int64_t id) {
  Statement s = db.prepare("SELECT status, report, report_markdown, report_files FROM calibrations WHERE id = ?1");
  s.bind(1, id);
  if (!s.step()) return std::nullopt;
  return CalibrationReportTexts{s.text("status"), s.opt_text("report"), s.opt_text("report_markdown"),
                                s.opt_text("report_files")};
}

CalibrationCancelResult request_calibration_cancel(Db& db, std::int64_t id, const std::string& now) {
  CalibrationCancelResult r;
  static_cast<CancelResult&>(r) = request_cancel(db, kCalibrations, id, now);
  if (r.outcome != CancelOutcome::cancelled && r.outcome != CancelOutcome::cancel_requested) return r;
  // Its unfinished jobs, unless another unfinished calibration (not being cancelled) waits for them.
  Statement j = db.prepare(
      "SELECT cj.job_id FROM calibration_jobs cj JOIN jobs ON jobs.id = cj.job_id "
      "WHERE cj.calibration_id = ?1 AND jobs.status IN ('queued', 'running') AND NOT EXISTS ("
      "  SELECT 1 FROM calibration_jobs o JOIN calibrations c ON c.id = o.calibration_id "
      "  WHERE o.job_id = cj.job_id AND o.calibration_id <> ?1 AND c.status IN ('queued', 'running') "
      "  AND c.cancel_requested = 0) ORDER BY cj.job_id");
  j.bind(1, id);
  while (j.step()) r.jobs_to_cancel.push_back(j.int64("job_id"));
  return r;
}

}  // namespace scree::server
