#include "store/job_store.hpp"

#include <nlohmann/json.hpp>

namespace scree::server {

namespace {

std::string job_columns() {
  return std::string(kWorkRowColumns) +
         ", progress_phase, progress_fraction, progress_time_s, progress_end_time_s, particle_steps_per_s, eta_s, "
         "estimated_grains, estimated_memory_bytes, estimated_cpu_s, "
         "(SELECT json_group_array(tag) FROM job_tags WHERE job_id = jobs.id) AS tags";
}

JobRow read_job(const Statement& s) {
  JobRow j;
  read_work_row(s, j);
  j.progress.phase = s.opt_text("progress_phase");
  j.progress.fraction = s.real("progress_fraction");
  j.progress.time_s = s.opt_real("progress_time_s");
  j.progress.end_time_s = s.opt_real("progress_end_time_s");
  j.progress.particle_steps_per_s = s.opt_real("particle_steps_per_s");
  j.progress.eta_s = s.opt_real("eta_s");
  if (const auto cpu_s = s.opt_real("estimated_cpu_s"))
    j.estimate = JobEstimate{s.real("estimated_grains"), s.real("estimated_memory_bytes"), *cpu_s};
  const auto tags = nlohmann::json::parse(s.text("tags"), nullptr, false);
  if (tags.is_array())
    for (const auto& t : tags) j.tags.push_back(t.get<std::string>());
  return j;
}

}  // namespace

InsertOutcome insert_job(Db& db, const NewJob& job, const std::string& now) {
  if (const auto earlier = find_idempotent(db, kJobs, job.idempotency_key, job.spec_sha256, job.owner)) return *earlier;
  Statement ins = db.prepare(
      "INSERT INTO jobs (name, status, spec, spec_sha256, idempotency_key, created_at, updated_at, spec_hash, "
      "owner_key, owner_name, estimated_grains, estimated_memory_bytes, estimated_cpu_s) "
      "VALUES (?1, 'queued', ?2, ?3, ?4, ?5, ?5, ?6, ?7, ?8, ?9, ?10, ?11)");
  ins.bind(1, job.name).bind(2, job.spec).bind(3, job.spec_sha256).bind(4, job.idempotency_key).bind(5, now);
  if (!job.spec_hash.empty()) ins.bind(6, job.spec_hash);
  ins.bind(7, job.owner.key_sha256).bind(8, job.owner.name);
  if (job.estimate)
    ins.bind(9, job.estimate->moving_grains).bind(10, job.estimate->memory_bytes).bind(11, job.estimate->cpu_s);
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
  Statement spc =
      db.prepare("INSERT INTO job_species (job_id, species, mass_kg, mass_fraction) VALUES (?1, ?2, ?3, ?4)");
  for (const SpeciesMass& sp : job.species) {
    spc.reset();
    spc.bind(1, id).bind(2, sp.name).bind(3, sp.mass_kg).bind(4, total_kg > 0 ? sp.mass_kg / total_kg : 0.0);
    spc.run();
  }
  return {InsertStatus::created, id};
}

std::optional<JobRow> find_job(Db& db, std::int64_t id) {
  Statement s = db.prepare("SELECT " + job_columns() + ", spec FROM jobs WHERE id = ?1");
  s.bind(1, id);
  if (!s.step()) return std::nullopt;
  JobRow j = read_job(s);
  j.spec = s.text("spec");
  return j;
}

std::optional<CachedJob> find_job_by_spec_hash(Db& db, const std::string& spec_hash) {
  Statement s = db.prepare(
      "SELECT id, status FROM jobs WHERE spec_hash = ?1 AND status IN ('succeeded', 'queued', 'running') "
      "AND cancel_requested = 0 "
      "ORDER BY status = 'succeeded' DESC, CASE WHEN status = 'succeeded' THEN -id ELSE id END LIMIT 1");
  s.bind(1, spec_hash);
  if (!s.step()) return std::nullopt;
  return CachedJob{s.int64("id"), s.text("status")};
}

std::vector<JobRow> list_jobs(Db& db, const JobFilter& f) {
  Statement s =
      db.prepare("SELECT " + job_columns() +
                 " FROM jobs WHERE (?1 IS NULL OR status = ?1) AND (?2 IS NULL OR name = ?2)"
                 " AND (?3 IS NULL OR EXISTS (SELECT 1 FROM job_tags t WHERE t.job_id = jobs.id AND t.tag = ?3))"
                 " AND (?4 IS NULL OR id < ?4) AND (?6 IS NULL OR owner_name = ?6) ORDER BY id DESC LIMIT ?5");
  s.bind(1, f.status).bind(2, f.name).bind(3, f.tag);
  if (f.before_id) s.bind(4, *f.before_id);
  s.bind(5, f.limit).bind(6, f.owner);
  return s.rows(read_job);
}

std::optional<ClaimedJob> claim_next_job(Db& db, const std::string& now) {
  const auto id = claim_next(db, kJobs, now);
  if (!id) return std::nullopt;
  Statement s = db.prepare(
      "SELECT id, spec, slurm_job_id, cancel_requested, "
      "(SELECT count(*) FROM jobs WHERE status = 'queued') AS queued_after FROM jobs WHERE id = ?1");
  s.bind(1, *id);
  s.step();
  return ClaimedJob{s.int64("id"), s.text("spec"), s.opt_text("slurm_job_id"), s.int64("cancel_requested") != 0,
                    s.int64("queued_after")};
}

double owner_cpu_s_in_flight(Db& db, const std::optional<std::string>& owner_key) {
  Statement s = db.prepare(
      "SELECT total(estimated_cpu_s) AS cpu_s FROM jobs WHERE owner_key IS ?1 AND status IN ('queued', 'running')");
  s.bind(1, owner_key);
  s.step();
  return s.real("cpu_s");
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
  return s.opt_text("slurm_job_id");
}

std::vector<SlurmJobRef> running_slurm_jobs_to_cancel(Db& db) {
  Statement s = db.prepare(
      "SELECT id, slurm_job_id FROM jobs WHERE status = 'running' AND cancel_requested = 1 "
      "AND slurm_job_id IS NOT NULL ORDER BY id");
  std::vector<SlurmJobRef> out;
  while (s.step()) out.push_back({s.int64("id"), s.text("slurm_job_id")});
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
  complete_running(db, kJobs, id, status, error, now,
                   "progress_fraction = CASE WHEN ?2 = 'succeeded' AND cancel_requested = 0 THEN 1 "
                   "ELSE progress_fraction END");
}

}  // namespace scree::server
