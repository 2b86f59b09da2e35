#pragma once
// The calibrations table (POST /v1/calibrations) and calibration_jobs, the jobs each calibration
// waited for: submission with Idempotency-Key, lookup, listing, the runner's claim / progress /
// complete cycle and cancel. Crash recovery and counts are the shared life cycle
// (store/work_lifecycle.hpp) on kCalibrations. Functions take the Db of a Store::write or
// Store::read call, so the caller decides the transaction.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "store/db.hpp"
#include "store/id_page.hpp"
#include "store/work_lifecycle.hpp"

namespace scree::server {

inline constexpr WorkTable kCalibrations{
    "calibrations", "request_sha256",
    "stage = NULL, simulations_done = 0, simulations_total = 0, jobs_submitted = 0, cache_hits = 0", "id", "0"};

struct CalibrationProgress {
  std::optional<std::string> stage;    // baseline, signatures, calibration, validation, holdouts, report
  std::int64_t simulations_done = 0;   // distinct simulations requested so far that have finished
  std::int64_t simulations_total = 0;  // distinct simulations requested so far (grows stage by stage)
  std::int64_t jobs_submitted = 0;     // of those, new jobs queued for this calibration
  std::int64_t cache_hits = 0;         // of those, served by an existing job with the same spec_hash
};

struct CalibrationRow : WorkRow {
  std::int64_t experiment_id = 0;
  std::string request;  // the normalised request JSON text (empty when not selected)
  CalibrationProgress progress;
  std::optional<std::string> verdict;  // JSON text of the verdict summary, when succeeded
};

struct NewCalibration {
  std::string name;
  std::int64_t experiment_id = 0;
  std::string request;  // normalised JSON text
  std::string request_sha256;
  std::optional<std::string> idempotency_key;
  Owner owner;
};

InsertOutcome insert_calibration(Db& db, const NewCalibration& c, const std::string& now);

std::optional<CalibrationRow> find_calibration(Db& db, std::int64_t id);

struct CalibrationFilter : IdPage {
  std::optional<std::string> status, owner;  // owner: the creating key's name
  std::optional<std::int64_t> experiment_id;
};
// Newest first; request is not selected.
std::vector<CalibrationRow> list_calibrations(Db& db, const CalibrationFilter& filter);

struct ClaimedCalibration {
  std::int64_t id = 0;
  std::string request;
  Owner owner;  // its jobs get the same owner
};
// Marks the oldest queued calibration running (attempts + 1, progress reset) and returns it.
std::optional<ClaimedCalibration> claim_next_calibration(Db& db, const std::string& now);

void update_calibration_progress(Db& db, std::int64_t id, const CalibrationProgress& p, const std::string& now);

// Links a job to a calibration (idempotent).
void link_calibration_job(Db& db, std::int64_t calibration_id, std::int64_t job_id);

// The ids of the jobs linked to a calibration, ascending.
std::vector<std::int64_t> calibration_job_ids(Db& db, std::int64_t calibration_id);

// True when a cancel of the calibration was requested.
bool calibration_cancel_requested(Db& db, std::int64_t id);

struct CalibrationOutcome {
  std::string status;  // succeeded, failed, cancelled, or queued (shutdown: run again later)
  std::optional<std::string> error;
  std::optional<std::string> verdict, report, report_markdown, report_files;  // JSON / Markdown texts
};
// Final transition of a running calibration; one whose cancel was requested ends cancelled.
void complete_calibration(Db& db, std::int64_t id, const CalibrationOutcome& outcome, const std::string& now);

struct CalibrationReportTexts {
  std::string status;
  std::optional<std::string> report, report_markdown, report_files;
};
std::optional<CalibrationReportTexts> find_calibration_report(Db& db, std::int64_t id);

// A queued calibration is cancelled at once; a running one gets cancel_requested (its runner
// stops). Also returns the ids of its jobs still queued or running that no other unfinished
// calibration waits for: the caller cancels them. (Crash recovery, requeue_running on
// kCalibrations, leaves their jobs to requeue_running on kJobs; a calibration run again reuses
// them through the cache.)
struct CalibrationCancelResult : CancelResult {
  std::vector<std::int64_t> jobs_to_cancel;
};
CalibrationCancelResult request_calibration_cancel(Db& db, std::int64_t id, const std::string& now);

}  // namespace scree::server
