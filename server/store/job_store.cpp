#include "store/job_store.hpp"

#include <nlohmann/json.hpp>

namespace scree::server {

bool is_job_status(const std::string& s) {
  for (const char* k : kJobStatuses)
    if (s == k) return true;
  return false;
}

bool is_final_status(const std::string& s) { return s == "succeeded" || s == "failed" || s == "cancelled"; }

namespace {

constexpr const char* kJobColumns =
    "id, name, status, created_at, updated_at, started_at, finished_at, attempts, cancel_requested, "
    "progress_phase, progress_fraction, progress_time_s, progress_end_time_s, particle_steps_per_s, eta_s, "
    "error, revision, (SELECT json_group_array(tag) FROM job_tags WHERE job_id = jobs.id)";

JobRow read_job(const Statement& s) {
  JobRow j;
  j.id = s.int64(0);
  j.name = s.text(1);
  j.status = s.text(2);
  j.created_at = s.text(3);
  j.updated_at = s.text(4);
  j.started_at = s.opt_text(5);
  j.finished_at = s.opt_text(6);
  j.attempts = static_cast<int>(s.int64(7));
  j.cancel_requested = s.int64(8) != 0;
  j.progress.phase = s.opt_text(9);
  j.progress.fraction = s.real(10);
  j.progress.time_s = s.opt_real(11);
  j.progress.end_time_s = s.opt_real(12);
  j.progress.particle_steps_per_s = s.opt_real(13);
  j.progress.eta_s = s.opt_real(14);
  j.error = s.opt_text(15);
  j.revision = s.int64(16);
  const auto tags = nlohmann::json::parse(s.text(17), nullptr, false);
  if (tags.is_array())
    for (const auto& t : tags) j.tags.push_back(t.get<std::string>());
  return j;
}

}  // namespace

InsertOutcome insert_job(Db& db, const NewJob& job, const std::string& now) {
  if (job.idempotency_key) {
    Statement s = db.prepare("SELECT id, spec_sha256 FROM jobs WHERE idempotency_key = ?1");
    s.bind(1, *job.idempotency_key);
    if (s.step()) {
      const bool same = s.text(1) == job.spec_sha256;
      return {same ? InsertStatus::replayed : InsertStatus::key_conflict, s.int64(0)};
    }
  }
  Statement ins = db.prepare(
      "INSERT INTO jobs (name, status, spec, spec_sha256, idempotency_key, created_at, updated_at, spec_hash) "
      "VALUES (?1, 'queued', ?2, ?3, ?4, ?5, ?5, ?6)");
  ins.bind(1, job.name).bind(2, job.spec).bind(3, job.spec_sha256).bind(4, job.idempotency_key).bind(5, now);
  if (!job.spec_hash.empty()) ins.bind(6, job.spec_hash);
  ins.run();
  const std::int64_t id = db.last_insert_rowid();
  Statement tag = db.prepare("INSERT OR IGNORE INTO job_tags (job_id, tag) VALUES (?1, ?2)");
  for (const std::string& t : job.tags) {
    tag.reset();
    tag.bind(1, id).bind(2, t);
    tag.run();
  }
  double total_kg = 0.0;
  for (const SpeciesMass& sp : job.species) total_kg += sp.mass_kg;
  Statement spc = db.prepare("INSERT INTO job_species (job_id, species, mass_kg, mass_fraction) VALUES (?1, ?2, ?3, ?4)");
  for (const SpeciesMass& sp : job.species) {
    spc.reset();
    spc.bind(1, id).bind(2, sp.name).bind(3, sp.mass_kg).bind(4, total_kg > 0 ? sp.mass_kg / total_kg : 0.0);
    spc.run();
  }
  return {InsertStatus::created, id};
}

std::optional<JobRow> find_job(Db& db, std::int64_t id) {
  Statement s = db.prepare(std::string("SELECT ") + kJobColumns + ", spec FROM jobs WHERE id = ?1");
  s.bind(1, id);
  if (!s.step()) return std::nullopt;
  JobRow j = read_job(s);
  j.spec = s.text(18);
  return j;
}

std::optional<CachedJob> find_job_by_spec_hash(Db& db, const std::string& spec_hash) {
  Statement s = db.prepare(
      "SELECT id, status FROM jobs WHERE spec_hash = ?1 AND status IN ('succeeded', 'queued', 'running') "
      "AND cancel_requested = 0 "
      "ORDER BY status = 'succeeded' DESC, CASE WHEN status = 'succeeded' THEN -id ELSE id END LIMIT 1");
  s.bind(1, spec_hash);
  if (!s.step()) return std::nullopt;
  return CachedJob{s.int64(0), s.text(1)};
}

std::vector<JobRow> list_jobs(Db& db, const JobFilter& f) {
  Statement s = db.prepare(std::string("SELECT ") + kJobColumns +
                           " FROM jobs WHERE (?1 IS NULL OR status = ?1) AND (?2 IS NULL OR name = ?2)"
                           " AND (?3 IS NULL OR EXISTS (SELECT 1 FROM job_tags t WHERE t.job_id = jobs.id AND t.tag = ?3))"
                           " AND (?4 IS NULL OR id < ?4) ORDER BY id DESC LIMIT ?5");
  s.bind(1, f.status).bind(2, f.name).bind(3, f.tag);
  if (f.before_id) s.bind(4, *f.before_id);
  s.bind(5, f.limit);
  std::vector<JobRow> out;
  while (s.step()) out.push_back(read_job(s));
  return out;
}

std::optional<ClaimedJob> claim_next_job(Db& db, const std::string& now) {
  Statement s = db.prepare(
      "UPDATE jobs SET status = 'running', started_at = ?1, updated_at = ?1, attempts = attempts + 1, "
      "progress_fraction = 0, progress_phase = NULL, progress_time_s = NULL, eta_s = NULL, error = NULL, "
      "revision = revision + 1 "
      "WHERE id = (SELECT id FROM jobs WHERE status = 'queued' ORDER BY slurm_job_id IS NULL, id LIMIT 1) "
      "RETURNING id, spec, slurm_job_id, cancel_requested");
  s.bind(1, now);
  if (!s.step()) return std::nullopt;
  ClaimedJob c{s.int64(0), s.text(1), s.opt_text(2), s.int64(3) != 0};
  s.run();
  Statement q = db.prepare("SELECT count(*) FROM jobs WHERE status = 'queued'");
  if (q.step()) c.queued_after = q.int64(0);
  return c;
}

void set_slurm_job_id(Db& db, std::int64_t id, const std::string& slurm_job_id) {
  Statement s = db.prepare("UPDATE jobs SET slurm_job_id = ?2 WHERE id = ?1");
  s.bind(1, id).bind(2, slurm_job_id);
  s.run();
}

std::optional<std::string> slurm_job_id(Db& db, std::int64_t id) {
  Statement s = db.prepare("SELECT slurm_job_id FROM jobs WHERE id = ?1");
  s.bind(1, id);
  if (!s.step()) return std::nullopt;
  return s.opt_text(0);
}

std::vector<SlurmJobRef> running_slurm_jobs_to_cancel(Db& db) {
  Statement s = db.prepare(
      "SELECT id, slurm_job_id FROM jobs WHERE status = 'running' AND cancel_requested = 1 "
      "AND slurm_job_id IS NOT NULL ORDER BY id");
  std::vector<SlurmJobRef> out;
  while (s.step()) out.push_back({s.int64(0), s.text(1)});
  return out;
}

void update_progress(Db& db, std::int64_t id, const JobProgress& p, const std::string& now) {
  Statement s = db.prepare(
      "UPDATE jobs SET progress_phase = ?2, progress_fraction = ?3, progress_time_s = ?4, progress_end_time_s = ?5, "
      "particle_steps_per_s = ?6, eta_s = ?7, updated_at = ?8, revision = revision + 1 "
      "WHERE id = ?1 AND status = 'running'");
  s.bind(1, id).bind(2, p.phase).bind(3, p.fraction).bind(4, p.time_s).bind(5, p.end_time_s);
  s.bind(6, p.particle_steps_per_s).bind(7, p.eta_s).bind(8, now);
  s.run();
}

void complete_job(Db& db, std::int64_t id, const std::string& status, const std::optional<std::string>& error,
                  const std::string& now) {
  Statement s = db.prepare(
      "UPDATE jobs SET status = CASE WHEN cancel_requested = 1 THEN 'cancelled' ELSE ?2 END, "
      "error = CASE WHEN cancel_requested = 1 THEN NULL ELSE ?3 END, "
      "finished_at = CASE WHEN ?2 = 'queued' AND cancel_requested = 0 THEN NULL ELSE ?4 END, "
      "progress_fraction = CASE WHEN ?2 = 'succeeded' AND cancel_requested = 0 THEN 1 ELSE progress_fraction END, "
      "updated_at = ?4, revision = revision + 1 WHERE id = ?1 AND status = 'running'");
  s.bind(1, id).bind(2, status).bind(3, error).bind(4, now);
  s.run();
}

CancelResult request_cancel(Db& db, std::int64_t id, const std::string& now) {
  Statement q = db.prepare("SELECT status, slurm_job_id IS NOT NULL FROM jobs WHERE id = ?1");
  q.bind(1, id);
  if (!q.step()) return {CancelOutcome::not_found, ""};
  const std::string status = q.text(0);
  // A queued job with a Slurm job (back in the queue after a restart) still runs in the cluster:
  // the worker that re-attaches to it carries out the cancel (scancel).
  const bool in_cluster = q.int64(1) != 0;
  if (status == "queued" && !in_cluster) {
    Statement u = db.prepare(
        "UPDATE jobs SET status = 'cancelled', cancel_requested = 1, finished_at = ?2, updated_at = ?2, "
        "revision = revision + 1 WHERE id = ?1");
    u.bind(1, id).bind(2, now);
    u.run();
    return {CancelOutcome::cancelled, status};
  }
  if (status == "running" || status == "queued") {
    Statement u = db.prepare(
        "UPDATE jobs SET cancel_requested = 1, updated_at = ?2, revision = revision + 1 WHERE id = ?1");
    u.bind(1, id).bind(2, now);
    u.run();
    return {CancelOutcome::cancel_requested, status};
  }
  return {CancelOutcome::already_final, status};
}

int requeue_running(Db& db, const std::string& now) {
  Statement c = db.prepare(
      "UPDATE jobs SET status = 'cancelled', finished_at = ?1, updated_at = ?1, revision = revision + 1 "
      "WHERE status = 'running' AND cancel_requested = 1");
  c.bind(1, now);
  c.run();
  Statement s = db.prepare(
      "UPDATE jobs SET status = 'queued', started_at = NULL, updated_at = ?1, revision = revision + 1 "
      "WHERE status = 'running'");
  s.bind(1, now);
  s.run();
  return db.changes();
}

std::map<std::string, std::int64_t> count_by_status(Db& db, CountedTable table) {
  std::map<std::string, std::int64_t> out;
  for (const char* k : kJobStatuses) out[k] = 0;
  Statement s = db.prepare(table == CountedTable::jobs ? "SELECT status, count(*) FROM jobs GROUP BY status"
                                                       : "SELECT status, count(*) FROM calibrations GROUP BY status");
  while (s.step()) out[s.text(0)] = s.int64(1);
  return out;
}

}  // namespace scree::server
