#pragma once
// The jobs table and its satellites (job_tags, job_species): submission, lookup, listing and the
// worker's claim/progress/complete cycle. Cancel, crash recovery and counts are the shared life
// cycle (store/work_lifecycle.hpp) on kJobs. Functions take the Db of a Store::write or
// Store::read call, so the caller decides the transaction.
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "store/db.hpp"
#include "store/id_page.hpp"
#include "store/work_lifecycle.hpp"

namespace scree::server {

// Jobs in the shared life cycle. A queued job with a Slurm job (put back in the queue by a
// restart) still runs in the cluster: its cancel is requested, and the worker that re-attaches
// to it carries the cancel out (scancel). Such jobs are claimed first, so that they are
// re-attached without delay.
inline constexpr WorkTable kJobs{"jobs", "spec_sha256",
                                 "progress_fraction = 0, progress_phase = NULL, progress_time_s = NULL, eta_s = NULL",
                                 "slurm_job_id IS NULL, id", "slurm_job_id IS NOT NULL"};

struct JobProgress {
  std::optional<std::string> phase;
  double fraction = 0.0;                       // simulated time / end time, 0..1
  std::optional<double> time_s;                // simulated time reached (s)
  std::optional<double> end_time_s;            // simulated end time (s)
  std::optional<double> particle_steps_per_s;  // throughput (particle-steps per wall second)
  std::optional<double> eta_s;                 // estimated wall time left (s)
};

// The cost estimate a job was accepted with (spec/job_cost_estimate.hpp).
struct JobEstimate {
  double moving_grains = 0.0;
  double memory_bytes = 0.0;  // B
  double cpu_s = 0.0;         // CPU-seconds
};

struct JobRow : WorkRow {
  std::string spec;  // canonical spec JSON text (empty when not selected)
  std::vector<std::string> tags;
  JobProgress progress;
  std::optional<JobEstimate> estimate;  // nullopt for jobs from before estimates were stored
};

struct SpeciesMass {
  std::string name;
  double mass_kg = 0.0;
};

struct NewJob {
  std::string name;
  std::string spec;  // canonical JSON text
  std::string spec_sha256;
  std::optional<std::string> idempotency_key;
  std::vector<std::string> tags;
  std::vector<SpeciesMass> species;
  std::string spec_hash;  // the simulation's identity (store/spec_hash.hpp); empty: none
  Owner owner;
  std::optional<JobEstimate> estimate;
};

// The estimated CPU-seconds of the queued and running jobs of one owner (NULL key: the jobs
// without an owner), for the per-key admission limit.
double owner_cpu_s_in_flight(Db& db, const std::optional<std::string>& owner_key);

InsertOutcome insert_job(Db& db, const NewJob& job, const std::string& now);

std::optional<JobRow> find_job(Db& db, std::int64_t id);

// The calibration cache: the job that computes this simulation (same spec_hash), preferring a
// succeeded one (the newest), else one still queued or running (the oldest) whose cancel was not
// requested; nullopt when none.
struct CachedJob {
  std::int64_t id = 0;
  std::string status;
};
std::optional<CachedJob> find_job_by_spec_hash(Db& db, const std::string& spec_hash);

struct JobFilter : IdPage {
  std::optional<std::string> status, name, tag, owner;  // owner: the creating key's name
};
// Newest first; spec is not selected.
std::vector<JobRow> list_jobs(Db& db, const JobFilter& filter);

struct ClaimedJob {
  std::int64_t id = 0;
  std::string spec;
  std::optional<std::string> slurm_job_id;  // a Slurm job submitted by an earlier attempt
  bool cancel_requested = false;            // cancelled while queued with its Slurm job running
  std::int64_t queued_after = 0;            // jobs still queued once this one was claimed
};
// Marks the oldest queued job running and returns it; jobs that already have a Slurm job (put
// back in the queue by a restart) come first, so that they are re-attached without delay.
std::optional<ClaimedJob> claim_next_job(Db& db, const std::string& now);

// The Slurm job running job `id` (the Slurm executor stores it right after sbatch).
void set_slurm_job_id(Db& db, std::int64_t id, const std::string& slurm_job_id);
std::optional<std::string> slurm_job_id(Db& db, std::int64_t id);

struct SlurmJobRef {
  std::int64_t id = 0;
  std::string slurm_job_id;
};
// Running jobs with a pending cancel and a Slurm job: after a crash, their Slurm jobs must be
// cancelled before requeue_running() marks the jobs cancelled.
std::vector<SlurmJobRef> running_slurm_jobs_to_cancel(Db& db);

void update_progress(Db& db, std::int64_t id, const JobProgress& p, const std::string& now);

// complete_running on kJobs; a succeeded job's progress fraction becomes 1.
void complete_job(Db& db, std::int64_t id, const std::string& status, const std::optional<std::string>& error,
                  const std::string& now);

}  // namespace scree::server
